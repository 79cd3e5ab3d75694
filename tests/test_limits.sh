#!/usr/bin/env bash
# Huge but valid work is refused at the start with exit 2 and a message naming the limit and
# --no-limits (nutate/limits.h, docs/output.md): CSV rows, video frames, pixels of a frame,
# still or PNG figure; and `compare` refuses to decode an image or video frame over 8192 x 8192
# from its header (a 33 KB PNG that inflates to 16384 x 16384, a 40-byte GIF with a 12000 x
# 12000 screen) before allocating it. Nothing runs long here: the refusals come before any work,
# and a run with --no-limits is cut off by closing its pipe.
set -u
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0

nt_run rows "$NUTATE" simulate retrograde -o rows.csv --duration 100 --rate 1e6
nt_check '[ $rc = 2 ] && grep -q "100000001 rows is over the limit of 10000000" rows.err && grep -q -- "--no-limits" rows.err && [ ! -e rows.csv ]' \
  "simulate --duration 100 --rate 1e6 exits 2 naming the limit (rc $rc: $(head -1 rows.err))"
"$NUTATE" simulate retrograde -o - --duration 101 --rate 1e5 --no-limits 2>/dev/null | head -c 1000 > /dev/null
rc=${PIPESTATUS[0]}
nt_check '[ $rc = 141 ]' "with --no-limits the same size of run starts (and stops at the closed pipe, rc $rc)"

nt_run frames "$NUTATE" render direct -o f.mp4 --fps 240 --set view.time_scale=1e-4
nt_check '[ $rc = 2 ] && grep -q "48000000 frames is over the limit of 1000000" frames.err && [ ! -e f.mp4 ]' \
  "render --fps 240 with view.time_scale=1e-4 (48 M frames) exits 2 (rc $rc: $(head -1 frames.err))"

nt_run still "$NUTATE" still direct -o s.png --width 8192 --height 8192
nt_check '[ $rc = 2 ] && grep -q "67108864 pixels is over the limit of 16777216" still.err && [ ! -e s.png ]' \
  "still at 8192 x 8192 exits 2 (rc $rc: $(head -1 still.err))"
nt_run render "$NUTATE" render direct -o r.mp4 --width 8192 --height 4096
nt_check '[ $rc = 2 ] && grep -q "pixels is over the limit" render.err' "render at 8192 x 4096 exits 2 (rc $rc)"
nt_run plot "$NUTATE" plot retrograde -o p.png --width 8192 --height 8192
nt_check '[ $rc = 2 ] && grep -q "pixels is over the limit" plot.err && [ ! -e p.png ]' "plot -o PNG at 8192 x 8192 exits 2 (rc $rc)"
nt_run late "$NUTATE" still direct -t 100 -o late.png
nt_check '[ $rc = 2 ] && grep -q "past the scenario.s duration (20 s)" late.err' "still -t 100 names the real duration (rc $rc: $(head -1 late.err))"
nt_run ok4k "$NUTATE" still direct -o ok.png --width 4096 --height 64 --quiet --no-overlay --msaa 1
nt_check '[ $rc = 0 ]' "a frame within the limit renders (rc $rc)"

# A valid 16384 x 16384 1-bit grey PNG: 33 MB of zero rows, deflated to ~33 KB.
/usr/bin/python3 - <<'EOF'
import struct, zlib
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
w = h = 16384
raw = (b"\0" + bytes(w // 8)) * h
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 1, 0, 0, 0, 0)) \
    + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
open("bomb.png", "wb").write(png)
# A GIF whose logical screen is 12000 x 12000 around one 1 x 1 image (FFmpeg's own check stops
# 16384 x 16384; this one it would decode, into 550 MiB).
gif = b"GIF89a" + struct.pack("<HHBBB", 12000, 12000, 0, 0, 0) \
    + b"\x2c" + struct.pack("<HHHHB", 0, 0, 1, 1, 0x80) + b"\0\0\0\xff\xff\xff" \
    + b"\x02\x02\x44\x01\x00" + b"\x3b"
open("bomb.gif", "wb").write(gif)
EOF
nt_check '[ "$(stat -c %s bomb.png)" -lt 200000 ]' "the PNG bomb is small: $(stat -c %s bomb.png) bytes"
nt_run cpng "$NUTATE" compare bomb.png bomb.png
nt_check '[ $rc = 2 ] && grep -q "16384x16384 is 268435456 pixels, over the limit of 67108864" cpng.err' \
  "compare refuses the PNG bomb from its header (rc $rc: $(head -1 cpng.err))"
nt_run cgif "$NUTATE" compare bomb.gif bomb.gif
nt_check '[ $rc = 2 ] && grep -q "12000x12000 frames are 144000000 pixels, over the limit" cgif.err' \
  "compare refuses a video whose frames are over the limit (rc $rc: $(head -1 cgif.err))"
exit $fail
