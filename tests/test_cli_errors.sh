#!/usr/bin/env bash
# Every bad input exits 2 with "file:line: key: why" on stderr, never crashes, and leaves
# nothing at the output path; --help and --version work for every verb.
set -u
: "${NUTATE:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; checks=0

# expect CODE PATTERN OUTPUT -- command...: exit code, stderr matching PATTERN, no file at OUTPUT
expect() {
  local code=$1 pattern=$2 out=$3; shift 4
  checks=$((checks + 1))
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  if [ "$rc" -ne "$code" ]; then
    echo "FAIL: exit $rc (expected $code): $*"; sed 's/^/  stderr: /' "$tmp/stderr"; fails=$((fails + 1)); return
  fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" "$tmp/stderr"; then
    echo "FAIL: stderr does not match '$pattern': $*"; sed 's/^/  stderr: /' "$tmp/stderr"; fails=$((fails + 1)); return
  fi
  if [ -n "$out" ] && ls -A "$(dirname "$out")" | grep -q "$(basename "$out")"; then
    echo "FAIL: something was left at $out (or a temporary beside it): $*"; ls -la "$(dirname "$out")"; fails=$((fails + 1)); return
  fi
  echo "ok: $*"
}

w() { printf '%b' "$2" >"$tmp/$1"; }
w unknown_key.ini '[body]\nmass = 1\ncolour = red\n'
w bad_number.ini '[scenario]\nduration = 10\n[body]\nmass = 1O\n'
w impossible.ini '[body]\nmass = 1\ninertia = 1 1 5\n'
w unknown_section.ini '[bodyy]\nmass = 1\n'
w negative.ini '[body]\nshape = cylinder\nradius = -1\nlength = 1\nmass = 2\n'
w good.ini '[scenario]\nduration = 1\n[body]\nshape = box\nsize = 1 2 3\nmass = 4\n[initial]\nomega = 0 0 1\n'

for verb in "simulate -o $tmp/out.csv" "still -o $tmp/out.png" "render -o $tmp/out.mp4" "info"; do
  set -- $verb
  v=$1; shift
  out=""; [ "$#" -ge 2 ] && out=$2
  expect 2 "unknown_key.ini:3: body.colour: unknown key" "$out" -- "$NUTATE" $v "$tmp/unknown_key.ini" "$@"
  expect 2 "bad_number.ini:4: body.mass: '1O' is not a number" "$out" -- "$NUTATE" $v "$tmp/bad_number.ini" "$@"
  expect 2 "impossible.ini:3: body.inertia: a body that cannot exist" "$out" -- "$NUTATE" $v "$tmp/impossible.ini" "$@"
  expect 2 "unknown_section.ini:1: \[bodyy\]: unknown section" "$out" -- "$NUTATE" $v "$tmp/unknown_section.ini" "$@"
  expect 2 "negative.ini:3: body.radius: must be positive" "$out" -- "$NUTATE" $v "$tmp/negative.ini" "$@"
  expect 2 "missing.ini: cannot open" "$out" -- "$NUTATE" $v "$tmp/missing.ini" "$@"
  expect 2 "no such scenario file or preset" "$out" -- "$NUTATE" $v no-such-preset "$@"
  expect 2 "^nutate: --set: body.mass: must be a positive mass" "$out" -- "$NUTATE" $v "$tmp/good.ini" --set body.mass=-4 "$@"
  expect 2 "--set: body.mass: 'x' is not a number" "$out" -- "$NUTATE" $v "$tmp/good.ini" --set body.mass=x "$@"
done

# Unwritable outputs are bad input too, and leave nothing behind.
expect 2 "nodir/out.csv: cannot write" "$tmp/nodir/out.csv" -- "$NUTATE" simulate "$tmp/good.ini" -o "$tmp/nodir/out.csv"
expect 2 "nodir/out.png: cannot write" "$tmp/nodir/out.png" -- "$NUTATE" still "$tmp/good.ini" -o "$tmp/nodir/out.png"
expect 2 "nodir/out.mp4: cannot write" "$tmp/nodir/out.mp4" -- "$NUTATE" render "$tmp/good.ini" -o "$tmp/nodir/out.mp4"
expect 2 "unknown output type" "$tmp/out.avi" -- "$NUTATE" render "$tmp/good.ini" -o "$tmp/out.avi"
expect 2 "must be a .png" "$tmp/out.jpg" -- "$NUTATE" still "$tmp/good.ini" -o "$tmp/out.jpg"

# Bad usage.
expect 2 "not a verb" "" -- "$NUTATE" frobnicate
expect 2 "unknown option" "" -- "$NUTATE" simulate --frobnicate -o "$tmp/x.csv"
expect 2 "--width: needs a whole number" "" -- "$NUTATE" still --width abc -o "$tmp/x.png"
expect 2 "-o OUT.csv is required" "" -- "$NUTATE" simulate
expect 2 "--rate" "" -- "$NUTATE" simulate -o "$tmp/x.csv" --rate -5
expect 2 "" "" -- "$NUTATE"

# Help and version.
for v in render still simulate info plot compare presets; do
  expect 0 "" "" -- "$NUTATE" $v --help
  checks=$((checks + 1))
  if ! grep -q "usage" "$tmp/stdout"; then echo "FAIL: $v --help prints no usage"; fails=$((fails + 1)); fi
done
expect 0 "" "" -- "$NUTATE" --help
expect 0 "" "" -- "$NUTATE" --version
checks=$((checks + 1))
grep -qE '^nutate [0-9]+\.[0-9]+\.[0-9]+$' "$tmp/stdout" || { echo "FAIL: --version"; fails=$((fails + 1)); }

# presets: one per line, name then description; the three the issue names are there.
expect 0 "" "" -- "$NUTATE" presets
for p in retrograde direct direct-vs-retrograde dzhanibekov explorer1 dual-spin gravity-gradient; do
  checks=$((checks + 1))
  grep -qE "^$p +[A-Z]" "$tmp/stdout" || { echo "FAIL: preset $p missing from \`nutate presets\`"; fails=$((fails + 1)); }
done

echo "$((checks - fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
