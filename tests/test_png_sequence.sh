#!/usr/bin/env bash
# A PNG sequence appears whole or not at all (docs/output.md): frames are written into a
# temporary directory beside the pattern's and moved in only when complete; frames of the same
# pattern left by a longer earlier run are removed, and the command says so; an interrupted
# re-render leaves the previous sequence exactly as it was; two renders to one pattern at once
# leave one run's frames, never a mix, and no temporary or lock file.
set -u
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
sums() { (cd "$1" && md5sum $(ls | grep '^f_.*\.png$' | sort) 2>/dev/null); }
sz=(--width 64 --height 36 --quiet)

mkdir seq
"$NUTATE" render direct -o 'seq/f_%03d.png' "${sz[@]}" --fps 10 --duration 2; rc=$?
nt_check '[ $rc = 0 ] && [ "$(ls seq | wc -l)" = 20 ]' "a 20-frame sequence (rc $rc)"

# A shorter re-render: 8 frames, and the 12 stale ones go, with a note on stderr.
"$NUTATE" render direct -o 'seq/f_%03d.png' --width 64 --height 36 --fps 4 --duration 2 2> short.err; rc=$?
nt_check '[ $rc = 0 ] && [ "$(ls -A seq | tr "\n" " ")" = "f_000.png f_001.png f_002.png f_003.png f_004.png f_005.png f_006.png f_007.png " ]' \
  "a shorter re-render leaves exactly its 8 frames (rc $rc): $(ls -A seq | tr '\n' ' ')"
nt_check 'grep -q "removed 12 frames" short.err' "and says it removed 12 stale frames: $(cat short.err)"
# Files the pattern would not write are not its frames: never touched.
touch seq/f_7.png seq/f_0100.png seq/f_abc.png seq/other.png
"$NUTATE" render direct -o 'seq/f_%03d.png' "${sz[@]}" --fps 2 --duration 2; rc=$?
nt_check '[ $rc = 0 ] && [ -e seq/f_7.png ] && [ -e seq/f_0100.png ] && [ -e seq/f_abc.png ] && [ -e seq/other.png ] && [ ! -e seq/f_004.png ]' \
  "names the pattern cannot give (f_7, f_0100, f_abc) are left alone (rc $rc)"
rm seq/f_7.png seq/f_0100.png seq/f_abc.png seq/other.png

# Interrupted re-render: the previous sequence is intact, nothing else is left.
"$NUTATE" render direct -o 'seq/f_%03d.png' "${sz[@]}" --fps 10 --duration 2
before=$(sums seq)
"$NUTATE" render retrograde -o 'seq/f_%03d.png' "${sz[@]}" --fps 240 --duration 600 & pid=$!
seen=0
for k in $(seq 600); do   # wait (up to 60 s) for frames in its temporary directory
  t=$(ls -d seq/.f_*.tmp-* 2>/dev/null | head -1)
  [ -n "$t" ] && [ "$(ls "$t" 2>/dev/null | wc -l)" -ge 3 ] && { seen=1; break; }
  kill -0 $pid 2>/dev/null || break
  sleep 0.1
done
kill -INT $pid; wait $pid; rc=$?
nt_check '[ $seen = 1 ] && [ $rc = 130 ]' "a re-render interrupted with frames written exits 130 (rc $rc, seen $seen)"
nt_check '[ "$(sums seq)" = "$before" ] && [ "$(ls -A seq | wc -l)" = 20 ]' "and the previous 20 frames are intact, nothing else left: $(ls -A seq | grep -v '^f_' | tr '\n' ' ')"

# Two renders to one pattern at once: one run's frames, whole.
mkdir ra rb both
"$NUTATE" render direct -o 'ra/f_%02d.png' "${sz[@]}" --fps 12 --duration 1
"$NUTATE" render retrograde -o 'rb/f_%02d.png' "${sz[@]}" --fps 8 --duration 1
for round in 1 2 3; do
  "$NUTATE" render direct -o 'both/f_%02d.png' "${sz[@]}" --fps 12 --duration 1 & p1=$!
  "$NUTATE" render retrograde -o 'both/f_%02d.png' "${sz[@]}" --fps 8 --duration 1 & p2=$!
  wait $p1; r1=$?; wait $p2; r2=$?
  got=$(sums both)
  nt_check '[ $r1 = 0 ] && [ $r2 = 0 ] && { [ "$got" = "$(sums ra)" ] || [ "$got" = "$(sums rb)" ]; }' \
    "concurrent renders, round $round: the frames are exactly one run's ($(ls both | wc -l) frames)"
  nt_check '[ -z "$(ls -A both | grep -v "^f_")" ]' "  and no temporary directory or lock file is left"
done
exit $fail
