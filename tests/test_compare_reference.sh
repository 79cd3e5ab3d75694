#!/usr/bin/env bash
# nutate compare: PSNR against FFmpeg's psnr filter, SSIM and RMSE against an independent
# numpy/scipy implementation of Wang et al. 2004, on images made here; PNG flavours (grey,
# palette, alpha, 16 bits) decode to the same pixels; bad input exits 2 naming the file.
set -euo pipefail
: "${NUTATE:?}"
PY=/usr/bin/python3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W"
fail=0
check() { # check WHAT GOT WANT TOL
    if ! $PY -c "import sys; g, w, t = map(float, sys.argv[1:4]); sys.exit(0 if abs(g - w) <= t else 1)" "$2" "$3" "$4"; then
        echo "FAILED: $1: nutate $2, reference $3, tolerance $4"; fail=1
    else
        echo "ok   $1: nutate $2, reference $3 (tolerance $4)"
    fi
}

# Two pairs: random noise (low SSIM), and a smooth image with a small perturbation (high SSIM).
$PY - <<'PYEOF'
import numpy as np
from PIL import Image
rng = np.random.default_rng(7)
a = rng.integers(0, 256, (57, 83, 3), dtype=np.uint8)
b = np.clip(a.astype(int) + rng.integers(-25, 26, a.shape), 0, 255).astype(np.uint8)
Image.fromarray(a).save('noise_a.png'); Image.fromarray(b).save('noise_b.png')
y, x = np.mgrid[0:120, 0:160]
s = np.stack([128 + 100 * np.sin(x / 9.0), 128 + 90 * np.cos(y / 7.0), (x + y) % 256], -1)
s = np.clip(s, 0, 255).astype(np.uint8)
t = s.copy(); t[40:60, 50:90] = np.clip(t[40:60, 50:90].astype(int) + 12, 0, 255)
Image.fromarray(s).save('smooth_a.png'); Image.fromarray(t).save('smooth_b.png')
# PNG flavours of one image: grey 8, palette, RGBA, 16-bit grey
g = (s[..., 1]).astype(np.uint8)
Image.fromarray(g, 'L').save('grey8.png')
Image.fromarray(g.astype(np.uint16) * 257).save('grey16.png')   # mode I;16
Image.fromarray(g, 'L').convert('RGB').save('grey_rgb.png')
p = Image.fromarray(s).quantize(64); p.save('pal.png'); p.convert('RGB').save('pal_rgb.png')
rgba = np.dstack([s, np.full(s.shape[:2], 255, np.uint8)]); Image.fromarray(rgba, 'RGBA').save('rgba.png')
# 16 bits per channel RGB (PIL cannot write it; swscale does not map v to v * 257 exactly): a
# minimal PNG writer. v * 257 scales back to v exactly.
import struct, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
v = (s.astype('>u2') * 257)
raw = b''.join(b'\0' + v[r].tobytes() for r in range(v.shape[0]))
with open('smooth_a16.png', 'wb') as f:
    f.write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', v.shape[1], v.shape[0], 16, 2, 0, 0, 0))
            + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
PYEOF

# The reference: SSIM with scipy's Gaussian filter, sigma 1.5 truncated at radius 5 (11 taps),
# then the 'valid' region (the windows wholly inside the image), on BT.601 luma.
ref() {
    $PY - "$1" "$2" <<'PYEOF'
import sys
import numpy as np
from PIL import Image
from scipy.ndimage import gaussian_filter
a = np.asarray(Image.open(sys.argv[1]).convert('RGB'), dtype=np.float64)
b = np.asarray(Image.open(sys.argv[2]).convert('RGB'), dtype=np.float64)
def luma(im): return 0.299 * im[..., 0] + 0.587 * im[..., 1] + 0.114 * im[..., 2]
ya, yb = luma(a), luma(b)
f = lambda z: gaussian_filter(z, 1.5, truncate=5 / 1.5, mode='constant')[5:-5, 5:-5]
ma, mb = f(ya), f(yb)
va, vb, cab = f(ya * ya) - ma * ma, f(yb * yb) - mb * mb, f(ya * yb) - ma * mb
c1, c2 = (0.01 * 255) ** 2, (0.03 * 255) ** 2
ssim = ((2 * ma * mb + c1) * (2 * cab + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2))
rmse = np.sqrt(((a - b) ** 2).mean())
print(f"{ssim.mean():.9f} {rmse:.9f} {int(np.abs(a - b).max())}")
PYEOF
}
field() { $PY -c "import json, sys; v = json.load(sys.stdin)[sys.argv[1]]; print('null' if v is None else v)" "$1"; }
ffpsnr() {
    ffmpeg -hide_banner -nostats -i "$1" -i "$2" \
        -lavfi "[0:v]format=rgb24[a];[1:v]format=rgb24[b];[a][b]psnr" -f null - 2>&1 |
        sed -n 's/.*PSNR.* average:\([0-9.inf]*\).*/\1/p'
}

for pair in noise smooth; do
    set +e
    "$NUTATE" compare ${pair}_a.png ${pair}_b.png --json > $pair.json
    rc=$?
    set -e
    [ $rc -eq 1 ] || { echo "FAILED: $pair: differing images with default thresholds exit $rc, not 1"; fail=1; }
    read -r rssim rrmse rmax <<< "$(ref ${pair}_a.png ${pair}_b.png)"
    # ssim: float moments in nutate vs double in the reference; 1e-5 is 100x the float error.
    check "$pair ssim" "$(field ssim < $pair.json)" "$rssim" 1e-5
    check "$pair rmse" "$(field rmse < $pair.json)" "$rrmse" 1e-6
    check "$pair max_diff" "$(field max_diff < $pair.json)" "$rmax" 0
    # FFmpeg prints PSNR with 6 decimals.
    check "$pair psnr vs ffmpeg" "$(field psnr < $pair.json)" "$(ffpsnr ${pair}_a.png ${pair}_b.png)" 1e-5
done

# Identical files: exit 0, psnr null, ssim 1.
"$NUTATE" compare smooth_a.png smooth_a.png --json > same.json || { echo "FAILED: identical images exit non-zero"; fail=1; }
[ "$(field psnr < same.json)" = null ] || { echo "FAILED: psnr of identical images is not null"; fail=1; }
check "identical ssim" "$(field ssim < same.json)" 1 0

# PNG flavours decode to the same pixels: identical (exit 0 with the default thresholds).
for p in "grey8.png grey_rgb.png" "grey16.png grey_rgb.png" "pal.png pal_rgb.png" "rgba.png smooth_a.png" "smooth_a16.png smooth_a.png"; do
    # shellcheck disable=SC2086
    if "$NUTATE" compare $p --quiet; then echo "ok   same pixels: $p"; else echo "FAILED: $p differ"; fail=1; fi
done

# Thresholds: smooth pair differs by 12 in a 20x40 block.
"$NUTATE" compare smooth_a.png smooth_b.png --max-diff 12 --quiet || { echo "FAILED: --max-diff 12 should pass"; fail=1; }
if "$NUTATE" compare smooth_a.png smooth_b.png --max-diff 11 --quiet; then echo "FAILED: --max-diff 11 should fail"; fail=1; fi
# 20*40 = 800 pixels of 19200 = 4.1667 % differ by 12 (> threshold 11)
"$NUTATE" compare smooth_a.png smooth_b.png --pixel-threshold 11 --max-bad-pixels 800 --quiet || { echo "FAILED: 800 bad pixels allowed"; fail=1; }
if "$NUTATE" compare smooth_a.png smooth_b.png --pixel-threshold 11 --max-bad-pixels 4% --quiet; then echo "FAILED: 4% bad pixels should fail"; fail=1; fi
"$NUTATE" compare smooth_a.png smooth_b.png --pixel-threshold 11 --max-bad-pixels 4.2% --quiet || { echo "FAILED: 4.2% should pass"; fail=1; }
"$NUTATE" compare smooth_a.png smooth_b.png --diff diff.png --max-rmse 100 --quiet || { echo "FAILED: --max-rmse 100"; fail=1; }
[ -s diff.png ] || { echo "FAILED: no diff image"; fail=1; }

# Bad input: exit 2 and a message naming the file.
expect2() { # expect2 NEEDLE ARGS...
    local needle=$1; shift
    set +e; "$NUTATE" compare "$@" 2> err.txt > /dev/null; local rc=$?; set -e
    if [ $rc -ne 2 ] || ! grep -q -- "$needle" err.txt; then
        echo "FAILED: compare $* exit $rc (want 2), stderr: $(cat err.txt)"; fail=1
    else
        echo "ok   bad input: $* -> 2: $(head -1 err.txt)"
    fi
}
expect2 missing.png missing.png smooth_a.png
head -c 300 smooth_a.png > trunc.png
expect2 trunc.png smooth_a.png trunc.png
expect2 "160x120" smooth_a.png noise_a.png
expect2 "two files" smooth_a.png
expect2 "--max-diff" smooth_a.png smooth_b.png --max-diff x

"$NUTATE" compare --help > /dev/null || { echo "FAILED: --help"; fail=1; }
exit $fail
