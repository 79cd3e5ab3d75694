#!/usr/bin/env bash
# What a user meets first: `nutate help VERB` is `nutate VERB --help` (exit 0; an unknown verb
# exit 2); `--` ends the options (what follows is a scenario or a file even when it starts with
# a dash); an odd --width for MP4 is reported as the size written (H.264 pads to even), and the
# file has that size (ffprobe).
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0

for verb in render still simulate info plot compare presets; do
    set +e
    "$NUTATE" help "$verb" > "help_$verb.out" 2>&1; rc=$?
    "$NUTATE" "$verb" --help > "flag_$verb.out" 2>&1
    set -e
    if [ $rc -eq 0 ] && [ -s "help_$verb.out" ] && cmp -s "help_$verb.out" "flag_$verb.out"; then
        ok "help $verb = $verb --help"
    else bad "help $verb: exit $rc, $(diff "help_$verb.out" "flag_$verb.out" | head -3)"; fi
done
set +e
"$NUTATE" help bogus > /dev/null 2> bogus.err; rc=$?
"$NUTATE" help > help.out; rc_help=$?
"$NUTATE" help --help > help2.out; rc_help2=$?
set -e
[ $rc -eq 2 ] && grep -q "'bogus' is not a verb" bogus.err && ok "help bogus: exit 2, named" || bad "help bogus: exit $rc: $(cat bogus.err)"
[ $rc_help -eq 0 ] && grep -q "help VERB" help.out && ok "help alone: the usage" || bad "help alone: exit $rc_help"
[ $rc_help2 -eq 0 ] && cmp -s help.out help2.out && ok "help --help: the usage" || bad "help --help: exit $rc_help2"

# `--`: the same as without it for ordinary names; a dashed name after it is a scenario.
"$NUTATE" info retrograde --json > plain.json
"$NUTATE" info --json -- retrograde > dashdash.json
cmp -s plain.json dashdash.json && ok "info --json -- retrograde = info --json retrograde" || bad "-- changed info's output"
cp "$NUTATE_SOURCE_DIR/examples/retrograde.ini" ./-odd.ini
set +e
"$NUTATE" info --json -odd.ini > /dev/null 2> noddash.err; rc1=$?
"$NUTATE" info --json -- -odd.ini > odd.json 2> odd.err; rc2=$?
set -e
[ $rc1 -eq 2 ] && [ $rc2 -eq 0 ] && [ "$(json_field odd.json title)" = "$(json_field plain.json title)" ] && ok "-- -odd.ini: a file, not an option (exit $rc1 without --)" \
    || bad "-- -odd.ini: exit $rc1 / $rc2: $(cat odd.err)"

# An odd size for MP4: the file is 66x48 and the report says so.
if "$NUTATE" render retrograde --width 65 --height 47 --duration 0.5 --fps 4 -o odd.mp4 2> render.err; then
    size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0:s=x odd.mp4)
    [ "$size" = 66x48 ] && ok "65x47 MP4 is $size" || bad "65x47 MP4 is $size"
    grep -q "wrote odd.mp4: .* 66x48," render.err && grep -q "65x47 padded to 66x48" render.err \
        && ok "and stderr reports 66x48, padded from 65x47" || bad "report: $(cat render.err)"
else
    bad "render 65x47: $(tail -3 render.err)"
fi

# Small ones of the second hardening round.
set +e
"$NUTATE" help help > helphelp.out 2>&1; rc=$?
set -e
[ $rc -eq 0 ] && cmp -s helphelp.out help.out && ok "help help: the usage, exit 0" || bad "help help: exit $rc"
"$NUTATE" still retrograde -o a.png --width 32 --height 18 --time=1 --quiet && cp a.png b.png
set +e
"$NUTATE" compare a.png b.png --max-diff=200 --max-rmse=1 --diff=d.png > cmp.out 2> cmp.err; rc=$?
"$NUTATE" compare a.png b.png --max-diff > /dev/null 2> cmp2.err
"$NUTATE" compare a.png > /dev/null 2> cmp3.err
"$NUTATE" info retrograde --set view.time_scale=1e10 > /dev/null 2> ts.err
"$NUTATE" render retrograde -o x.mp4 --set view.time_scale=1e-300 --no-limits > /dev/null 2> frames.err
printf '[caption.1000]\nt = 1\ntext = a\n' > c1000.ini
"$NUTATE" info c1000.ini > /dev/null 2> c1000.err
set -e
[ $rc -eq 0 ] && [ -s d.png ] && ok "compare --max-diff=200 --diff=d.png: --opt=value works" || bad "compare --opt=value: exit $rc: $(cat cmp.err)"
for f in cmp2.err cmp3.err; do
    [ "$(grep -c '(see' $f)" = 1 ] && ok "$f: one \"(see ...)\" hint" || bad "$f: $(cat $f)"
done
grep -q "view.time_scale: must be in \[0, 1e7\]" ts.err && ok "a range message states both bounds" || bad "time_scale: $(cat ts.err)"
[ "$(wc -c < frames.err)" -lt 200 ] && grep -q "e+" frames.err && ok "a huge frame count is short: $(head -1 frames.err)" \
    || bad "frame count: $(head -c 300 frames.err)"
grep -q "c1000.ini:1: \[caption.1000\]: at most 32 captions" c1000.err && ok "[caption.1000]: at most 32 captions" \
    || bad "[caption.1000]: $(cat c1000.err)"
"$NUTATE" render rw-jitter -o j.gif --duration 0.05 --width 32 --height 18 --fps 5 2> j.err
grep -q "(0.05 s simulated)" j.err && ok "render reports 0.05 s simulated" || bad "simulated: $(cat j.err)"
exit $fail
