# nutate render -o x.gif with no size or rate: the GIF defaults (640 x 360, 15 fps) are applied
# (ffprobe reads them back), the default animation stays under 3 MB, a given --fps wins, and a
# rate a GIF cannot carry is refused.
set -eu
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
fail=0
nt_workdir
"$NUTATE" render -o default.gif --quiet
probe() {
    ffprobe -v error -select_streams v:0 -show_entries stream=width,height,r_frame_rate -of csv=p=0 "$1"
}
got=$(probe default.gif)
size=$(stat -c %s default.gif)
echo "default animation as GIF: $got, $size bytes"
[ "$got" = "640,360,15/1" ] || { echo "FAILED: GIF defaults: got $got, want 640,360,15/1"; fail=1; }
[ "$size" -lt 3000000 ] || { echo "FAILED: $size bytes, over 3 MB"; fail=1; }
# Given values win: a short run at 10 fps and 320 x 180.
"$NUTATE" render retrograde --duration 1 --fps 10 --width 320 --height 180 -o given.gif --quiet
got=$(probe given.gif)
[ "$got" = "320,180,10/1" ] || { echo "FAILED: given size and rate: got $got"; fail=1; }
# A GIF's delays are whole 1/100 s and browsers slow any under 2/100 s: 50 fps is the most, and
# more is refused up front (exit 2, nothing written), where ffmpeg's muxer once failed mid-run
# with "cannot write: Invalid argument".
"$NUTATE" render retrograde --duration 0.4 --fps 50 --width 160 --height 90 -o fifty.gif --quiet
got=$(probe fifty.gif)
[ "$got" = "160,90,50/1" ] || { echo "FAILED: 50 fps GIF: got $got"; fail=1; }
set +e
"$NUTATE" render retrograde --duration 0.4 --fps 240 --width 160 --height 90 -o fast.gif --quiet 2> fast.err
rc=$?
set -e
if [ $rc -ne 2 ] || [ -e fast.gif ] || ! grep -q "fast.gif: fps 240: .*at most 50 fps" fast.err; then
    echo "FAILED: --fps 240 to a GIF: exit $rc, $(cat fast.err)"; fail=1
fi
# Other formats keep 1280 x 720 at 30 fps.
"$NUTATE" render retrograde --duration 0.2 -o short.mp4 --quiet
got=$(probe short.mp4)
[ "$got" = "1280,720,30/1" ] || { echo "FAILED: MP4 defaults: got $got"; fail=1; }
exit $fail
