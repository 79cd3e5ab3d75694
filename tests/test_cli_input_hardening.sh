#!/usr/bin/env bash
# Hostile input through the command (docs/scenario.md "Limits"): a stiff scenario stops at once
# with exit 3 naming the step and the keys instead of running for days, and a signal ends a
# long integration between two rows; every rejection of input is exit 2 with its key and line;
# info and the other verbs agree; messages never echo control characters; long lines up to the
# limit parse; text that is not UTF-8 is refused; the size limit holds. `timeout` only guards
# against a hang (it ends the test as a failure); no timing is asserted.
set -u
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0

# expect CODE PATTERN -- command...: exit CODE, stderr matching PATTERN (grep -E), nothing left
# in the working directory's out/ (where every output goes).
expect() {
    local code=$1 pattern=$2
    shift 3
    rm -rf out && mkdir out
    timeout 120 "$@" >stdout 2>stderr
    local rc=$?
    if [ "$rc" -ne "$code" ]; then
        echo "FAIL: exit $rc (expected $code): $*"; sed 's/^/  stderr: /' stderr | cut -c1-300; fail=1; return
    fi
    if [ -n "$pattern" ] && ! grep -qE -- "$pattern" stderr; then
        echo "FAIL: stderr does not match '$pattern': $*"; sed 's/^/  stderr: /' stderr | cut -c1-300; fail=1; return
    fi
    if [ -n "$(ls -A out)" ]; then
        echo "FAIL: left in out/: $(ls -A out | tr '\n' ' '): $*"; fail=1; return
    fi
    if LC_ALL=C grep -q $'[\x01-\x08\x0b-\x1f\x7f]' stderr; then
        echo "FAIL: a raw control character in the message: $*"; fail=1; return
    fi
    echo "ok: exit $rc: $(head -c 150 stderr | head -1)"
}

# 3: a needle-thin body (valid, but its spin makes the step ~1e-9 s) stops with exit 3 at once.
expect 3 'the step fell to .* at t = .*limit of 1e\+08.*body\.inertia' -- \
    "$NUTATE" simulate direct --set "body.inertia=1e-12 1e6 1e6" -o out/in.csv --rate 1
expect 3 'the step fell to .*body\.inertia' -- \
    "$NUTATE" still direct --set "body.inertia=1e-12 1e6 1e6" -t 10 -o out/in.png
expect 2 '^nutate: --set: integrator\.step: 2e-08 s makes 1e\+09 steps' -- \
    "$NUTATE" simulate direct --set integrator.method=rk4 --set integrator.step=2e-8 -o out/in.csv --rate 1
expect 2 '^nutate: --set: integrator\.step:' -- \
    "$NUTATE" still direct --set integrator.method=rk4 --set integrator.step=2e-8 -o out/in.png

# 3: a legitimate but long integration (1e8 rk4 steps, the bound, ~15 s) between two rows
# (--rate 0.05: rows at 0 and 20 s): SIGTERM once the temporary exists ends it, 143, nothing left.
mkdir -p long
(cd long && exec "$NUTATE" simulate direct --set integrator.method=rk4 --set integrator.step=2e-7 \
    --rate 0.05 -o out.csv --quiet) &
pid=$!
seen=0
for k in $(seq 600); do
    compgen -G "long/.*.tmp-*" >/dev/null && { seen=1; break; }
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
done
kill -TERM "$pid" 2>/dev/null
wait "$pid"
rc=$?
if [ "$seen" = 1 ] && [ "$rc" = 143 ] && [ -z "$(ls -A long)" ]; then
    echo "ok: SIGTERM inside one long integration: exit 143, nothing left"
else
    echo "FAIL: SIGTERM inside one long integration: temporary seen $seen, exit $rc, left: $(ls -A long | tr '\n' ' ')"
    fail=1
fi

# 8: out-of-range values are bad input with their key, in info as in simulate and still.
for set in body.mass=1e308 damper.damping=1e308 damper.inertia=1e-300 integrator.step=1e-300; do
    key=${set%%=*}
    expect 2 "^nutate: --set: ${key//./\\.}:" -- "$NUTATE" info direct --set "$set"
    expect 2 "^nutate: --set: ${key//./\\.}:" -- "$NUTATE" simulate direct --set "$set" -o out/x.csv
    expect 2 "^nutate: --set: ${key//./\\.}:" -- "$NUTATE" still direct --set "$set" -o out/x.png
done
printf '[body]\nmass = 2\n\n[damper]\ndamping = 1e308\n' > stiff.ini
expect 2 '^nutate: stiff\.ini:5: damper\.damping:' -- "$NUTATE" simulate stiff.ini -o out/x.csv
printf '[scenario]\ntitle = two\npanes = direct no-such-pane\n' > panes.ini
expect 2 '^nutate: panes\.ini:3: scenario\.panes: no-such-pane' -- "$NUTATE" still panes.ini -o out/x.png
printf '[scenario]\npanes = panes.ini\n' > nested.ini
expect 2 '^nutate: nested\.ini:2: scenario\.panes: .*itself a composite' -- "$NUTATE" still nested.ini -o out/x.png
printf '[scenario]\ntitle = a\n\n[body]\nmass = 1\0\n' > nul.ini
expect 2 '^nutate: nul\.ini:5: a NUL byte' -- "$NUTATE" info nul.ini
printf '[body]\nmass = 1\x1b[2J\n' > esc.ini
expect 2 '^nutate: esc\.ini:2: body\.mass: .1\\x1b\[2J. is not a number' -- "$NUTATE" simulate esc.ini -o out/x.csv
expect 2 'unknown key' -- "$NUTATE" info direct --set $'body.ma\x1bss=1'
expect 2 "^nutate: --duration: .*'1\\\\x1b\\[2J'" -- "$NUTATE" simulate direct --duration $'1\x1b[2J' -o out/x.csv
expect 2 '^nutate still: out/x\\x1b\.jpg: the output must be a \.png' -- "$NUTATE" still direct -o $'out/x\x1b.jpg'

# 10: the message names the real duration; a long --set value says why; the size limit holds.
expect 2 "past the scenario's duration \(20 s\)" -- "$NUTATE" still direct -t 100 -o out/x.png
long=$(head -c 4000 /dev/zero | tr '\0' x)
expect 2 '^nutate: --set: scenario\.title: 4000 bytes long: at most 255 bytes' -- \
    "$NUTATE" info direct --set "scenario.title=$long"
expect 2 '^nutate: --set: expected SECTION\.KEY=VALUE .*…$' -- "$NUTATE" info direct --set "$long"
truncate -s 72M big.ini
expect 2 '^nutate: big\.ini: larger than 64 MiB' -- "$NUTATE" info big.ini

# 6: long lines up to the stated 8190 bytes (Debian's libinih has a 200-byte buffer).
for n in 199 1000 8000 8190; do
    python3 -c "import sys; n = int(sys.argv[1]); print('[scenario]\n# ' + 'c' * (n - 2) + '\nduration = 3')" "$n" > c$n.ini
    expect 0 '' -- "$NUTATE" info c$n.ini
done
python3 -c "print('[scenario]\n# ' + 'c' * 8189 + '\nduration = 3')" > c8191.ini
expect 2 '^nutate: c8191\.ini:2: line longer than 8190' -- "$NUTATE" info c8191.ini
python3 -c "print('[scenario]\ntitle = ' + 't' * 191)" > t199.ini
expect 0 '' -- "$NUTATE" info --json t199.ini
[ "$(json_field stdout title | wc -c)" = 192 ] && echo "ok: the 191-byte title arrives whole" ||
    { echo "FAIL: the 191-byte title: $(json_field stdout title | wc -c)"; fail=1; }
python3 -c "print('[scenario]\ntitle = ' + 't' * 992)" > t1000.ini
expect 2 '^nutate: t1000\.ini:2: scenario\.title: 992 bytes long: at most 255 bytes' -- "$NUTATE" info t1000.ini

# 7: text that is not UTF-8 is refused with file, line and key; info --json is always JSON.
printf '[scenario]\ntitle = a\xffb\n' > utf.ini
for verb in info simulate still plot; do
    case $verb in info) extra=();; simulate) extra=(-o out/x.csv);; still) extra=(-o out/x.png);; plot) extra=(-o out/x.png);; esac
    expect 2 '^nutate: utf\.ini:2: scenario\.title: not valid UTF-8' -- "$NUTATE" $verb utf.ini "${extra[@]}"
done
odd=$(printf 'n\xffame\x01.ini')
cp "$NUTATE_SOURCE_DIR/examples/direct.ini" ./"$odd"
if "$NUTATE" info --json "$odd" > odd.json && python3 -c "import json; json.load(open('odd.json', encoding='utf-8'))"; then
    echo "ok: info --json of a file whose name is not UTF-8 is valid JSON"
else
    echo "FAIL: info --json of a file whose name is not UTF-8"; fail=1
fi

exit $fail
