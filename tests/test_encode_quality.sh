#!/usr/bin/env bash
# The MP4's quality against a lossless reference of the same frames, so a faster encoder path
# (the RGB -> YUV conversion, x264's settings or threads) cannot lose quality unseen: A = FFV1
# (rgb24, lossless) made by ffmpeg from a PNG sequence nutate rendered, B = nutate's H.264 of the
# same frames (checked by --framemd5), `render retrograde` at 1280x720, 30 frames, the defaults
# (veryfast, crf 18). Worst-frame and mean PSNR over RGB must stay within 0.2 dB of what the
# writer gave with libswscale's conversion, measured on the 2-core AMD EPYC machine (x264 on 3
# frame threads): worst 36.56 dB, mean 37.28 dB (nt_rgba_to_yuv420: 36.56 / 37.27).
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
num_ok() { /usr/bin/python3 -c "import sys; sys.exit(0 if ($1) else 1)"; }
R=(retrograde --width 1280 --height 720 --fps 30 --duration 1 --quiet)
"$NUTATE" render "${R[@]}" -o f_%03d.png --framemd5 png.md5
"$NUTATE" render "${R[@]}" -o b.mp4 --framemd5 mp4.md5
nt_check "cmp -s png.md5 mp4.md5" "the PNG and the MP4 renders are of the same frames"
nt_check "[ \"\$(ls f_*.png | wc -l)\" = 30 ]" "30 PNG frames"
ffmpeg -loglevel error -y -framerate 30 -i f_%03d.png -c:v ffv1 -pix_fmt rgb24 a.mkv
compare_expect 0 quality a.mkv b.mp4 --min-psnr 30
psnr=$(json_field quality.json psnr); mean=$(json_field quality.json psnr_mean)
echo "     H.264 against lossless: PSNR worst $psnr dB, mean $mean dB (libswscale's: 36.56, 37.28)"
nt_check "num_ok '$psnr >= 36.56 - 0.2 and $mean >= 37.28 - 0.2'" "PSNR within 0.2 dB of libswscale's conversion"
nt_check "num_ok '$psnr < 60'" "the reference is not the video itself"
exit $fail
