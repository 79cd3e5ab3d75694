#!/usr/bin/env bash
# nutate compare on a directory of image pairs against a shell loop of ImageMagick's
# `compare -metric RMSE` over the same pairs (Debian's imagemagick, /usr/bin/compare), and the
# agreement of the metrics:
#   - speed: one `nutate compare EXPECTED_DIR ACTUAL_DIR --json` (all metrics, SSIM included, on
#     --jobs threads, default the processors) against the loop, wall and CPU (user + sys) each;
#   - RMSE: nutate's (0-255) against ImageMagick's normalised RMSE x 255, every pair, to 1e-3;
#   - PSNR: nutate's against FFmpeg's psnr filter (rgb24 "average"), PSNR_CHECKS pairs, to 1e-3 dB;
#   - one 3840x2160 pair (two nutate renders): bench_compare's time for the metrics with SSIM.
#
#   bench/compare_dirs.sh [BUILD_DIR] [PAIRS]      (defaults: build, 200 pairs of 1280x720)
# The inputs: two 1280x720 nutate renders; pair i is render (i mod 2) rolled by 7 i px (so no two
# pairs are the same bytes) against the same frame with a band of rows brightened by i mod 9
# levels (every ninth pair identical) and, for a third of them, a 40x40 block replaced.
# Prints the load average and the CPU with the figures (docs/benchmarks.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$here/build}" && pwd)"
pairs="${2:-200}"
PSNR_CHECKS=${PSNR_CHECKS:-12}
nutate="$build/nutate"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W"

echo "cpu:  $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) processors"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$nutate" still retrograde -t 2 --width 1280 --height 720 -o r0.png --quiet
"$nutate" still dzhanibekov -t 2 --width 1280 --height 720 -o r1.png --quiet
mkdir -p exp act
/usr/bin/python3 - "$pairs" <<'PY'
import sys
import numpy as np
from PIL import Image
n = int(sys.argv[1])
base = [np.asarray(Image.open(f"r{k}.png").convert("RGB")) for k in (0, 1)]
for i in range(n):
    e = np.roll(base[i % 2], 7 * i, axis=1)
    a = e.copy().astype(np.int16)
    a[300:330, :, :] += i % 9
    if i % 3 == 1:
        a[100:140, 200 + i:240 + i, :] = (i * 37) % 256
    a = np.clip(a, 0, 255).astype(np.uint8)
    Image.fromarray(e).save(f"exp/f{i:04d}.png", compress_level=1)
    Image.fromarray(a).save(f"act/f{i:04d}.png", compress_level=1)
PY

names=$(cd exp && ls)
# nutate: one process, every pair.
TIMEFORMAT='%R %U %S'
{ time "$nutate" compare exp act --json > nutate.json 2> nutate.err || true; } 2> nutate.time
# ImageMagick: one process per pair, as a shell loop would.
{ time (for f in $names; do
          printf '%s ' "$f"; /usr/bin/compare -metric RMSE "exp/$f" "act/$f" null: 2>&1 || true; echo
        done > im.txt); } 2> im.time
read -r nw nu ns < nutate.time
read -r iw iu is < im.time
echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$nw" "$nu" "$ns" "$iw" "$iu" "$is" "$pairs" <<'PY'
import json, sys
nw, nu, ns, iw, iu, is_ = map(float, sys.argv[1:7]); n = int(sys.argv[7])
d = json.load(open("nutate.json"))
ours = {p["name"]: p for p in d["pairs"]}
im = {}
for line in open("im.txt"):
    name, rest = line.split(" ", 1)
    im[name] = float(rest.split("(")[1].split(")")[0]) * 255.0
worst = max(abs(ours[k]["rmse"] - v) for k, v in im.items())
assert len(im) == n == d["count"], (len(im), n, d["count"])
print(f"pairs: {n} of {d['pairs'][0]['width']}x{d['pairs'][0]['height']}, {d['passed']} identical, jobs {d['jobs']}")
print(f"nutate compare DIR DIR:        wall {nw:6.2f} s   cpu {nu + ns:6.2f} s (user {nu:.2f} + sys {ns:.2f})")
print(f"ImageMagick compare loop:      wall {iw:6.2f} s   cpu {iu + is_:6.2f} s (user {iu:.2f} + sys {is_:.2f})")
print(f"ratio: {iw / nw:.1f}x faster in wall time, {(iu + is_) / (nu + ns):.1f}x less CPU")
print(f"rmse: largest |nutate - ImageMagick x 255| over {n} pairs = {worst:.2e} (want <= 1e-3)")
sys.exit(0 if worst <= 1e-3 else 1)
PY
ok=$?
# PSNR against FFmpeg's psnr filter on the first pairs that differ.
checked=0; worst=0
for f in $names; do
    [ $checked -lt "$PSNR_CHECKS" ] || break
    ours=$(/usr/bin/python3 -c "import json,sys; d=json.load(open('nutate.json')); p=[p for p in d['pairs'] if p['name']==sys.argv[1]][0]; print(p['psnr'] if p['psnr'] is not None else 'inf')" "$f")
    [ "$ours" = inf ] && continue
    theirs=$(ffmpeg -hide_banner -nostats -i "exp/$f" -i "act/$f" \
             -lavfi '[0:v]format=rgb24[a];[1:v]format=rgb24[b];[a][b]psnr' -f null - 2>&1 | sed -n 's/.*average:\([0-9.]*\).*/\1/p')
    worst=$(/usr/bin/python3 -c "import sys; print(max(float(sys.argv[1]), abs(float(sys.argv[2]) - float(sys.argv[3]))))" "$worst" "$ours" "$theirs")
    checked=$((checked + 1))
done
echo "psnr: largest |nutate - FFmpeg| over $checked pairs = $worst dB (want <= 1e-3)"
/usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) <= 1e-3 else 1)" "$worst" || ok=1

# One 3840x2160 pair: the default metrics (SSIM included) and with antialiasing, in-process
# medians, wall and CPU.
"$nutate" still retrograde -t 2 --width 3840 --height 2160 -o big0.png --quiet
"$nutate" still retrograde -t 2.02 --width 3840 --height 2160 -o big1.png --quiet
echo "3840x2160 (bench_compare, load $(cut -d' ' -f1 /proc/loadavg)):"
"$build/bench_compare" big0.png big1.png | head -2
{ time "$nutate" compare big0.png big1.png --min-ssim 0 -q || true; } 2> big.time
echo "3840x2160 whole nutate compare process (PNG decoding included): wall/user/sys $(cat big.time) s"
exit $ok
