#!/usr/bin/env bash
# A render in chunks (docs/scale-out.md): render --plan gives the frame count; each --chunk K/4
# renders frames byte-identical to those of the whole render (its --framemd5 lines are lines
# A+1..B of the whole's), begins with a keyframe and carries its timestamps; nutate concat joins
# the parts without re-encoding into a video that ffprobe decodes without error, with the whole
# render's frame count, duration and timestamps and every frame within 45 dB PSNR of it; concat
# refuses other codec parameters, a gap, an overlap and the wrong order, naming the part; WebM
# joins too; a PNG sequence takes --frames, numbered by the global frame index.
set -uo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
# The default frame size (what a user gets, and what the 45 dB holds for at the default quality:
# at 320 x 180 two H.264 encodes of the same frames at crf 18 differ by ~41 dB), 40 frames.
opts=(retrograde --fps 10 --duration 4 --quiet)
"$NUTATE" render "${opts[@]}" --plan > plan.json
frames=$(json_field plan.json frames)
nt_check '[ "$frames" -eq 40 ] && [ "$(json_field plan.json fps)" = 10 ]' "render --plan: $frames frames at 10 fps"
"$NUTATE" render "${opts[@]}" --chunk 2/4 --plan > plan2.json
nt_check '[ "$(json_field plan2.json first)" = $((frames / 4)) ] && [ "$(json_field plan2.json last)" = $((2 * frames / 4)) ]' "--plan --chunk 2/4 gives its range"

"$NUTATE" render "${opts[@]}" -o whole.mp4 --framemd5 whole.md5
for k in 1 2 3 4; do
    "$NUTATE" render "${opts[@]}" --chunk $k/4 -o part$k.mp4 --framemd5 part$k.md5 || { echo "FAILED: chunk $k"; fail=1; }
done
grep -v '^#' whole.md5 > whole.lines
ok=1
for k in 1 2 3 4; do
    a=$(((k - 1) * frames / 4)); b=$((k * frames / 4))
    sed -n "$((a + 1)),${b}p" whole.lines > want$k.lines
    grep -v '^#' part$k.md5 | cmp -s - want$k.lines || { echo "   chunk $k: its framemd5 lines differ from lines $((a + 1))..$b"; ok=0; }
    first=$(ffprobe -v error -select_streams v -show_packets -show_entries packet=pts_time,flags -of csv=p=0 part$k.mp4 | head -1)
    want_t=$(python3 -c "print('%.6f' % ($a / 10))")
    [[ $first == "$want_t,K"* ]] || { echo "   chunk $k: first packet $first, want $want_t,K... (a keyframe at frame $a's time)"; ok=0; }
done
nt_check '[ $ok -eq 1 ]' "each chunk's frames are the whole render's (framemd5 lines A+1..B), each begins with a keyframe at its own time"

"$NUTATE" concat part1.mp4 part2.mp4 part3.mp4 part4.mp4 -o joined.mp4 --quiet
nt_check '[ $? -eq 0 ] && [ -s joined.mp4 ]' "concat joins the four parts"
err=$(ffmpeg -v error -i joined.mp4 -f null - 2>&1)
nt_check '[ -z "$err" ]' "ffmpeg decodes the joined video without an error"
probe() { ffprobe -v error -select_streams v -count_frames -show_entries stream=nb_read_frames,duration -of csv=p=0 "$1"; }
nt_check '[ "$(probe joined.mp4)" = "$(probe whole.mp4)" ] && [ "$(probe joined.mp4 | cut -d, -f2)" = "$frames" ]' "the joined video has the whole render's duration and $frames frames ($(probe joined.mp4))"
ts() { ffprobe -v error -select_streams v -show_frames -show_entries frame=pts_time -of csv=p=0 "$1" | cut -d, -f1 | grep .; }
nt_check '[ "$(ts joined.mp4)" = "$(ts whole.mp4)" ]' "and its timestamps, frame by frame"
"$NUTATE" compare whole.mp4 joined.mp4 --min-psnr 45 --json > psnr.json; rc=$?
nt_check '[ $rc -eq 0 ]' "every frame within 45 dB PSNR of the whole render ($(python3 -c "import json; d = json.load(open('psnr.json')); print({k: d[k] for k in d if 'psnr' in k})" 2>&1))"

refuse() { # refuse NAME PATTERN PARTS...
    local name=$1 pattern=$2; shift 2
    "$NUTATE" concat "$@" -o bad.mp4 2> refuse.err; local rc=$?
    if [ $rc -eq 2 ] && grep -q -- "$pattern" refuse.err && [ ! -e bad.mp4 ]; then echo "ok   concat refuses $name: $(cat refuse.err)"
    else echo "FAILED: concat $name: exit $rc, $(cat refuse.err)"; fail=1; fi
}
"$NUTATE" render retrograde --width 160 --height 90 --fps 10 --duration 4 --quiet --chunk 2/4 -o small2.mp4
refuse "other codec parameters" "part 2, small2.mp4: another frame size" part1.mp4 small2.mp4 part3.mp4 part4.mp4
refuse "a gap" "part 3, part4.mp4: .*a gap" part1.mp4 part2.mp4 part4.mp4
"$NUTATE" render "${opts[@]}" --frames $((frames / 4 - 2)):$((2 * frames / 4)) -o over2.mp4
refuse "an overlap" "part 2, over2.mp4: .*an overlap" part1.mp4 over2.mp4 part3.mp4 part4.mp4
refuse "the wrong order" "part 3, part2.mp4: .*the wrong order" part1.mp4 part3.mp4 part2.mp4 part4.mp4
refuse "a first part that does not start at 0" "part 1, part2.mp4: .*not 0" part2.mp4 part3.mp4 part4.mp4
refuse "a whole render's part with B-frames" "part 2, part2.mp4: another codec configuration" whole.mp4 part2.mp4

small=(retrograde --width 320 --height 180 --fps 10 --duration 4 --quiet)
for k in 1 2; do "$NUTATE" render "${small[@]}" --chunk $k/2 -o w$k.webm; done
"$NUTATE" render "${small[@]}" -o whole.webm
"$NUTATE" concat w1.webm w2.webm -o joined.webm --quiet
nt_check '[ $? -eq 0 ] && [ -z "$(ffmpeg -v error -i joined.webm -f null - 2>&1)" ] && [ "$(ts joined.webm)" = "$(ts whole.webm)" ]' "WebM parts join too, with the whole render's timestamps"

mkdir seq whole_seq
"$NUTATE" render "${small[@]}" -o whole_seq/f_%03d.png
"$NUTATE" render "${small[@]}" --frames 3:6 -o seq/f_%03d.png
"$NUTATE" render "${small[@]}" --frames 8:9 -o seq/f_%03d.png
nt_check '[ "$(ls seq | tr "\n" " ")" = "f_003.png f_004.png f_005.png f_008.png " ] && cmp -s seq/f_004.png whole_seq/f_004.png && cmp -s seq/f_008.png whole_seq/f_008.png' "a PNG sequence takes --frames, numbered by the global index, and keeps the other chunks' frames"
"$NUTATE" render "${opts[@]}" --frames 5:5 -o x.mp4 2> e1.err
nt_check '[ $? -eq 2 ] && grep -q "0 <= A < B" e1.err' "--frames 5:5 is refused"
"$NUTATE" render "${opts[@]}" --chunk 5/4 -o x.mp4 2> e2.err
nt_check '[ $? -eq 2 ] && grep -q "1 <= K <= N" e2.err' "--chunk 5/4 is refused"
exit $fail
