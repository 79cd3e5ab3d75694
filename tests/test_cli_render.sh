#!/usr/bin/env bash
# nutate render / still through the command, read back by real tools:
# - a short default render: ffprobe says h264, yuv420p, the right size, frame count and
#   duration; the moov atom comes before mdat (+faststart);
# - odd frame sizes render; WebM is VP9; GIF is gif; a %04d.png pattern makes a sequence;
# - a still decodes (libpng via python's zlib reader below), is not blank, and two runs give
#   identical bytes;
# - the default output name is the first scenario's name + .mp4, in the working directory.
set -u
: "${NUTATE:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; checks=0
ok() { checks=$((checks + 1)); if eval "$1"; then echo "ok: $2"; else echo "FAIL: $2"; fails=$((fails + 1)); fi; }
probe() { ffprobe -v error -select_streams v:0 -count_frames -show_entries "stream=$2" -of default=nw=1:nk=1 "$1"; }

"$NUTATE" render --width 320 --height 180 --duration 1 --fps 30 -o "$tmp/d.mp4" --quiet || { echo "FAIL: render"; exit 1; }
ok '[ "$(probe "$tmp/d.mp4" codec_name)" = h264 ]' "mp4 is H.264"
ok '[ "$(probe "$tmp/d.mp4" pix_fmt)" = yuv420p ]' "mp4 is yuv420p"
ok '[ "$(probe "$tmp/d.mp4" width),$(probe "$tmp/d.mp4" height)" = "320,180" ]' "mp4 is 320x180"
ok '[ "$(probe "$tmp/d.mp4" nb_read_frames)" = 30 ]' "1 s at 30 fps is 30 frames"
dur=$(ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 "$tmp/d.mp4")
ok 'python3 -c "import sys; sys.exit(0 if abs($dur - 1.0) < 0.034 else 1)"' "duration 1 s within a frame (got $dur)"
ok 'python3 - "$tmp/d.mp4" <<PY
import struct, sys
f = open(sys.argv[1], "rb").read()
i, order = 0, []
while i + 8 <= len(f):
    size, kind = struct.unpack(">I4s", f[i:i + 8])
    if size == 1:
        size = struct.unpack(">Q", f[i + 8:i + 16])[0]
    order.append(kind.decode())
    if size < 8:
        break
    i += size
sys.exit(0 if "moov" in order and "mdat" in order and order.index("moov") < order.index("mdat") else 1)
PY' "moov before mdat (+faststart)"

"$NUTATE" render retrograde --width 161 --height 91 --duration 0.5 -o "$tmp/odd.mp4" --quiet
ok '[ -s "$tmp/odd.mp4" ] && [ "$(probe "$tmp/odd.mp4" nb_read_frames)" = 15 ]' "odd size 161x91 renders"
"$NUTATE" render retrograde --width 160 --height 90 --duration 0.5 -o "$tmp/r.webm" --quiet
ok '[ "$(probe "$tmp/r.webm" codec_name)" = vp9 ]' "webm is VP9"
"$NUTATE" render retrograde --width 160 --height 90 --duration 0.5 --fps 10 -o "$tmp/r.gif" --quiet
ok '[ "$(probe "$tmp/r.gif" codec_name)" = gif ]' "gif is GIF"
"$NUTATE" render retrograde --width 160 --height 90 --duration 0.5 --fps 10 -o "$tmp/seq_%04d.png" --quiet
ok '[ -f "$tmp/seq_0000.png" ] && [ -f "$tmp/seq_0004.png" ] && [ ! -f "$tmp/seq_0005.png" ]' "PNG sequence numbered from 0, 5 frames"

"$NUTATE" still -t 3 --width 320 --height 180 -o "$tmp/a.png" || { echo "FAIL: still"; exit 1; }
"$NUTATE" still -t 3 --width 320 --height 180 -o "$tmp/b.png"
ok 'cmp -s "$tmp/a.png" "$tmp/b.png"' "a still is identical bytes on two runs"
ok 'python3 - "$tmp/a.png" <<PY
import struct, sys, zlib
d = open(sys.argv[1], "rb").read()
assert d[:8] == b"\x89PNG\r\n\x1a\n"
i, idat, w = 8, b"", 0
while i < len(d):
    n, t = struct.unpack(">I4s", d[i:i + 8])
    c = d[i + 8:i + 8 + n]
    if t == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", c[:10])
        assert (w, h, depth, ctype) == (320, 180, 8, 6), (w, h, depth, ctype)
    if t == b"IDAT":
        idat += c
    i += 12 + n
raw = zlib.decompress(idat)
stride = 1 + 4 * w
# count distinct colours in unfiltered-independent way: use the filter-0 agnostic byte spread
rows = [raw[y * stride + 1:(y + 1) * stride] for y in range(180)]
distinct = len(set(rows))
sys.exit(0 if distinct > 60 else 1)
PY' "a still decodes as 320x180 RGBA8 and is not blank"

(cd "$tmp" && "$NUTATE" render direct --width 160 --height 90 --duration 0.2 --quiet)
ok '[ -s "$tmp/direct.mp4" ]' "default output name: SCENARIO.mp4 in the working directory"
ok '[ -z "$(ls -A "$tmp" | grep tmp-)" ]' "no temporaries left behind"

# --preview: half the size asked for (even), the same frames; a still's preview likewise.
"$NUTATE" render direct --width 322 --height 182 --duration 0.4 --fps 10 --preview -o "$tmp/pv.mp4" --quiet
ok '[ "$(probe "$tmp/pv.mp4" width)x$(probe "$tmp/pv.mp4" height)" = 162x92 ]' "render --preview: half of 322x182, even"
ok '[ "$(probe "$tmp/pv.mp4" nb_read_frames)" = 4 ]' "render --preview: every frame"
"$NUTATE" still direct --width 320 --height 180 --preview -o "$tmp/pv.png" --quiet
ok '[ "$(probe "$tmp/pv.png" width)x$(probe "$tmp/pv.png" height)" = 160x90 ]' "still --preview: 160x90"

# Every example scenario renders, whole, at low resolution (5 fps, 160x90).
for p in $("$NUTATE" presets | awk '{print $1}'); do
  "$NUTATE" render "$p" --width 160 --height 90 --fps 5 -o "$tmp/preset-$p.mp4" --quiet
  ok '[ "$(probe "$tmp/preset-$p.mp4" codec_name)" = h264 ]' "preset $p renders"
done

echo "$((checks - fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
