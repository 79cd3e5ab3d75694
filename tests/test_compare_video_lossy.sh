#!/usr/bin/env bash
# nutate compare of a lossy video against its lossless original: A = FFV1 (rgb24, lossless) made
# by ffmpeg from a PNG sequence nutate rendered, B = nutate's own H.264 (crf 18) of the same frames
# (the same render, checked by --framemd5). Per-frame PSNR/SSIM must be sensible, the thresholds
# must give exit 0/1 as documented, and a frame replaced by another must be found by index.
#
# Numbers (dzhanibekov, 480x270, 20 frames, this machine): PSNR min 38.8 dB, mean 39.5 dB; SSIM
# min 0.9927. Nearly all of the loss is 4:2:0 chroma on the overlay's coloured text: the same
# frames through yuv420p losslessly (FFV1) lose about as much. The reader's old chroma
# interpolation gave ~3.5 dB less here (32.8 dB at 320x180, against 36.3 dB now), below 35.
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
say() { echo "$@"; }
bad() { echo "FAILED: $*"; fail=1; }
num_ok() { /usr/bin/python3 -c "import sys; sys.exit(0 if ($1) else 1)"; }
# The preset as it was measured above: no panels, no Poinsot ellipsoid (their fine lines and
# small text are more 4:2:0 chroma loss, not a property of the reader).
R=(dzhanibekov --set view.plots=none --set view.show_ellipsoid=false --width 480 --height 270 --fps 10 --duration 2 --quiet)
"$NUTATE" render "${R[@]}" -o f_%03d.png --framemd5 png.md5
"$NUTATE" render "${R[@]}" -o b.mp4 --framemd5 mp4.md5
cmp -s png.md5 mp4.md5 || bad "the PNG and the MP4 renders are not of the same frames"
[ "$(ls f_*.png | wc -l)" = 20 ] || bad "$(ls f_*.png | wc -l) PNG frames, want 20"
ffmpeg -loglevel error -y -framerate 10 -i f_%03d.png -c:v ffv1 -pix_fmt rgb24 a.mkv
# The reference is lossless: its frame 0 is the PNG.
ffmpeg -loglevel error -y -i a.mkv -frames:v 1 a0.png
"$NUTATE" compare f_000.png a0.png --quiet || bad "FFV1 rgb24 is not lossless here"

# 1. Lossy against lossless, within documented thresholds: exit 0. 35 dB / 0.98 for crf 18 (the
#    measured 38.8 dB / 0.9927 leave 3.8 dB and 0.013 of margin for changes to the frames' look).
compare_expect 0 lossy a.mkv b.mp4 --min-psnr 35 --min-ssim 0.98
psnr=$(json_field lossy.json psnr); psnr_mean=$(json_field lossy.json psnr_mean)
ssim=$(json_field lossy.json ssim); ssim_mean=$(json_field lossy.json ssim_mean)
pf=$(json_field lossy.json psnr_frame); sf=$(json_field lossy.json ssim_frame)
say "     psnr min $psnr dB (frame $pf), mean $psnr_mean; ssim min $ssim (frame $sf), mean $ssim_mean"
[ "$(json_field lossy.json frames)" = 20 ] || bad "lossy: $(json_field lossy.json frames) frames, want 20"
num_ok "35 < $psnr <= $psnr_mean < 60" || bad "lossy: psnr min $psnr mean $psnr_mean"
num_ok "0.98 < $ssim <= $ssim_mean < 1" || bad "lossy: ssim min $ssim mean $ssim_mean"
num_ok "0 <= $pf < 20 and 0 <= $sf < 20" || bad "lossy: worst frames $pf / $sf"
# With no threshold the contract asks for identical pixels: a lossy copy fails (1).
compare_expect 1 lossy-default a.mkv b.mp4
# The PSNR threshold applies to the worst frame: just below it passes, just above fails.
compare_expect 0 below a.mkv b.mp4 --min-psnr "$(/usr/bin/python3 -c "print($psnr - 0.01)")"
compare_expect 1 above a.mkv b.mp4 --min-psnr "$(/usr/bin/python3 -c "print($psnr + 0.01)")"
compare_expect 1 ssim-above a.mkv b.mp4 --min-ssim "$(/usr/bin/python3 -c "print(min($ssim + 1e-4, 1))")"

# 2. One frame of the reference replaced by another (frame 7 <- frame 15): found, by index.
mkdir m
cp f_*.png m/
cmp -s f_007.png f_015.png && bad "frames 7 and 15 are the same picture"
cp f_015.png m/f_007.png
ffmpeg -loglevel error -y -framerate 10 -i m/f_%03d.png -c:v ffv1 -pix_fmt rgb24 a2.mkv
compare_expect 1 changed a2.mkv b.mp4 --min-psnr 35 --min-ssim 0.98
for k in psnr_frame ssim_frame max_diff_frame; do
    [ "$(json_field changed.json $k)" = 7 ] || bad "changed: $k = $(json_field changed.json $k), want 7"
done
cpsnr=$(json_field changed.json psnr)
say "     changed frame 7: psnr $cpsnr dB, ssim $(json_field changed.json ssim), max_diff $(json_field changed.json max_diff)"
# A different picture is far below the codec's loss (measured 25.1 dB).
num_ok "$cpsnr < 30" || bad "changed: worst psnr $cpsnr, want < 30"
grep -q "frame 7" <("$NUTATE" compare a2.mkv b.mp4 --min-psnr 35 || true) || bad "changed: text report does not name frame 7"

# 3. The reader decodes nutate's H.264 as ffmpeg does (see tests/test_video_colour.c).
ffmpeg -loglevel error -y -i b.mp4 -pix_fmt rgb24 -c:v ffv1 bff.mkv
compare_expect 0 reader-vs-ffmpeg bff.mkv b.mp4 --max-diff 4 --min-psnr 45
exit $fail
