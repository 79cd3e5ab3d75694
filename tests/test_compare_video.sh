#!/usr/bin/env bash
# nutate compare on two videos: per-frame PSNR/SSIM, the worst frame's index, thresholds on the
# worst frame, different frame counts fail (1), different sizes are bad input (2). Videos are
# made by FFmpeg here: FFV1 (lossless, so the pixels are known) and H.264 MP4 (nutate's own).
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
ff() { ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=96x64:rate=10:duration=${2:-1}" "${@:3}" "$1"; }
ff a.mkv 1 -c:v ffv1 -pix_fmt rgb24
ff b.mkv 1 -c:v ffv1 -pix_fmt rgb24
# frame 6 (0-based) gets a red box: the worst frame must be 6
ff c.mkv 1 -vf "drawbox=enable='eq(n,6)':x=10:y=10:w=20:h=20:color=red:t=fill" -c:v ffv1 -pix_fmt rgb24
ff short.mkv 0.5 -c:v ffv1 -pix_fmt rgb24
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=64x48:rate=10:duration=1" -c:v ffv1 -pix_fmt rgb24 small.mkv
# BT.709, tagged: what nutate writes (untagged streams are read as BT.601, as FFmpeg does).
ff a.mp4 1 -vf scale=out_color_matrix=bt709 -colorspace bt709 -color_primaries bt709 -color_trc bt709 -c:v libx264 -pix_fmt yuv420p -crf 18
compare_expect 0 same a.mkv b.mkv
[ "$(json_field same.json frames)" = 10 ] || { echo "FAILED: same: $(json_field same.json frames) frames, want 10"; fail=1; }
[ "$(json_field same.json psnr)" = null ] || { echo "FAILED: identical videos have psnr $(json_field same.json psnr)"; fail=1; }

compare_expect 1 box a.mkv c.mkv --diff box-diff.png
for k in psnr_frame ssim_frame max_diff_frame; do
    [ "$(json_field box.json $k)" = 6 ] || { echo "FAILED: box: $k = $(json_field box.json $k), want 6"; fail=1; }
done
[ -s box-diff.png ] || { echo "FAILED: no diff image of the worst frame"; fail=1; }
# The box frame alone against the same frame of a: the video's worst PSNR is that image's PSNR.
ffmpeg -loglevel error -y -i a.mkv -vf "select=eq(n\,6)" -frames:v 1 fa.png
ffmpeg -loglevel error -y -i c.mkv -vf "select=eq(n\,6)" -frames:v 1 fc.png
set +e; "$NUTATE" compare fa.png fc.png --json > img.json; set -e
/usr/bin/python3 - box.json img.json <<'PYEOF' || fail=1
import json, sys
v, i = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
ok = abs(v["psnr"] - i["psnr"]) < 1e-9 and abs(v["ssim"] - i["ssim"]) < 1e-12 and v["max_diff"] == i["max_diff"]
# Mean PSNR from the MSE averaged over 10 frames, 9 identical: 10 log10(255^2 / (mse / 10))
# = worst + 10 dB. Mean SSIM = (9 + worst) / 10.
ok = ok and abs(v["psnr_mean"] - (v["psnr"] + 10)) < 1e-9 and abs(v["ssim_mean"] - (9 + v["ssim"]) / 10) < 1e-12
print(("ok  " if ok else "FAILED:") + " box: worst psnr %.4f ssim %.6f mean psnr %.4f ssim %.6f; frame alone psnr %.4f"
      % (v["psnr"], v["ssim"], v["psnr_mean"], v["ssim_mean"], i["psnr"]))
sys.exit(0 if ok else 1)
PYEOF
# thresholds apply to the worst frame
box_psnr=$(json_field box.json psnr)
"$NUTATE" compare a.mkv c.mkv --min-psnr "$(/usr/bin/python3 -c "print($box_psnr - 0.01)")" --quiet ||
    { echo "FAILED: --min-psnr just below the worst frame should pass"; fail=1; }
if "$NUTATE" compare a.mkv c.mkv --min-psnr "$(/usr/bin/python3 -c "print($box_psnr + 0.01)")" --quiet; then
    echo "FAILED: --min-psnr just above the worst frame should fail"; fail=1
fi

compare_expect 1 count a.mkv short.mkv
grep -q "10 frames" count.err && grep -q "5" count.err || { echo "FAILED: count message: $(cat count.err)"; fail=1; }
compare_expect 2 size a.mkv small.mkv
grep -q "96x64" size.err && grep -q "64x48" size.err || { echo "FAILED: size message: $(cat size.err)"; fail=1; }
compare_expect 2 mixed a.mkv fa.png
# H.264 decodes the same both times. Against a lossless original: test_compare_video_lossy.sh.
compare_expect 0 h264 a.mp4 a.mp4
[ "$(json_field h264.json frames)" = 10 ] || { echo "FAILED: h264: $(json_field h264.json frames) frames"; fail=1; }
exit $fail
