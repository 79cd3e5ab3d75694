#!/bin/bash
# nutate plot: figures in each format decode at the expected size and are not blank; the
# stability map works; a bad extension and an unwritable place exit 2 and leave nothing.
set -u
NUTATE=${NUTATE:?}
work=$(mktemp -d "${NUTATE_BUILD_DIR:-/tmp}/test_plot.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { if ! "$@"; then echo "FAILED: $*" >&2; fail=1; fi; }

# png_check FILE WIDTH HEIGHT [full]: checks the PNG's size and that its image data inflates
# to exactly height rows; with "full" also undoes the filters (pure Python: slow, so only for
# some) and checks the content: many distinct colours (antialiased lines and text) and neither
# all white nor mostly ink.
png_check() {
python3 - "$@" <<'PY'
import struct, sys, zlib
path, want_w, want_h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
full = len(sys.argv) > 4
data = open(path, 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
pos, idat, ihdr = 8, b'', None
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b'IHDR': ihdr = struct.unpack('>IIBBBBB', body)
    if kind == b'IDAT': idat += body
    pos += 12 + n
w, h, depth, ctype = ihdr[:4]
assert (w, h) == (want_w, want_h), f'size {w}x{h}, want {want_w}x{want_h}'
bpp = {2: 3, 6: 4}[ctype]
raw = zlib.decompress(idat)
assert len(raw) == h * (w * bpp + 1), f'image data {len(raw)} bytes'
if not full:
    print(f'{path}: {w}x{h}'); sys.exit(0)
stride, prev, rows = w * bpp, bytearray(w * bpp), []
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b, c = prev[i], prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(bytes(line)); prev = line
px = [r[i:i + 3] for r in rows[::4] for i in range(0, stride, bpp * 4)]
colours = len(set(px))
white = sum(1 for p in px if p == b'\xff\xff\xff') / len(px)
assert colours > 50, f'only {colours} colours: blank?'
assert 0.3 < white < 0.995, f'white fraction {white:.3f}'
print(f'{path}: {w}x{h}, {colours} colours, {white:.2f} white')
PY
}

check "$NUTATE" plot --help >/dev/null
check "$NUTATE" plot retrograde -o ts.png --quiet
check png_check ts.png 1600 1000
check "$NUTATE" plot retrograde -o small.png --width 800 --height 500 --quiet
check png_check small.png 800 500 full
# A composite overlays its panes; wheels and an orbit add panels (and height).
check "$NUTATE" plot direct-vs-retrograde -o dvr.png --quiet
check png_check dvr.png 1600 1000
check "$NUTATE" plot gravity-gradient --duration 3000 -o gg.png --quiet
check png_check gg.png 1600 1000
check "$NUTATE" plot dual-spin --set orbit.altitude=5e5 --duration 200 -o tall.png --quiet
check png_check tall.png 1600 1180 # five panels: taller
check "$NUTATE" plot dual-spin --duration 20 --panels omega,wheels -o ds.png --quiet
check png_check ds.png 1600 1000

check "$NUTATE" plot retrograde -o fig.svg --quiet
check python3 -c "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); assert r.tag.endswith('svg'), r.tag; assert r.get('width').startswith('800')" fig.svg
check "$NUTATE" plot retrograde -o fig.pdf --quiet
check test "$(head -c 5 fig.pdf)" = "%PDF-"
check grep -q "%%EOF" fig.pdf

check "$NUTATE" plot --stability-map gravity-gradient -o map.png --quiet
check png_check map.png 1400 1000
check "$NUTATE" plot --stability-map gravity-gradient --width 700 -o map-small.png --quiet
check png_check map-small.png 700 500 full
out=$("$NUTATE" plot --stability-map gravity-gradient -o map.svg)
check python3 -c "import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])" map.svg
# Box 0.3 x 0.2 x 1.0 m, 20 kg: I = 1.7333, 1.8167, 0.2167: k1 = 0.923077, k3 = 0.384615.
check grep -q "gravity-gradient: k1 = 0.923077, k3 = 0.384615 (lagrange)" <<<"$out"

# Bad input: exit 2, nothing left (no temporary either).
"$NUTATE" plot retrograde -o fig.jpg 2>err.txt; rc=$?
check test $rc -eq 2
check grep -q "jpg" err.txt
"$NUTATE" plot retrograde -o noext 2>/dev/null; check test $? -eq 2
"$NUTATE" plot retrograde -o no-such-dir/fig.png 2>/dev/null; check test $? -eq 2
mkdir ro && chmod 555 ro
if [ ! -w ro ]; then # (root can write anywhere)
    "$NUTATE" plot retrograde -o ro/fig.png 2>/dev/null; check test $? -eq 2
fi
"$NUTATE" plot retrograde --panels omega,bogus -o x.png 2>/dev/null; check test $? -eq 2
"$NUTATE" plot retrograde --panels wheels -o x.png 2>/dev/null; check test $? -eq 2
"$NUTATE" plot no-such-scenario -o x.png 2>/dev/null; check test $? -eq 2
check test ! -e fig.jpg
check test ! -e noext
check test ! -e x.png
check test -z "$(ls -A ro)"
check test -z "$(ls -a | grep '\.tmp-')"

exit $fail
