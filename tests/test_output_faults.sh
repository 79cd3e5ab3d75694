#!/usr/bin/env bash
# A write that fails half way (here: the file-size limit, `ulimit -f`, with SIGXFSZ ignored so
# the write returns EFBIG as a full disk returns ENOSPC) is exit 3 with a message for every kind
# of output: MP4, WebM, GIF, PNG, PNG sequence, CSV, framemd5, SVG, PDF; never a crash; nothing
# at OUT and no temporary left (a GIF used to crash in av_write_trailer and leave its temporary).
# Each output is made large enough (sizes measured) that the limit falls inside it.
set -u
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0

# limited KIB NAME CMD...: runs CMD in the fresh directory NAME under a KIB KiB file-size limit.
limited() {
  local kib=$1 name=$2; shift 2
  mkdir "$name"
  (cd "$name" && trap '' XFSZ && ulimit -f "$kib" && exec "$@") > "$name.out" 2> "$name.err"
  local rc=$?
  local left; left=$(ls -A "$name" | tr '\n' ' ')
  if [ $rc = 3 ] && grep -q "^nutate: .*\(too large\|writ\|cannot\)" "$name.err" && [ -z "$left" ]; then
    echo "ok   $name: exit 3, '$(head -1 "$name.err")', nothing left"
  else
    echo "FAILED: $name: exit $rc (want 3), left: '$left', stderr: $(cat "$name.err")"; fail=1
  fi
}

v=(--width 160 --height 90 --duration 3 --quiet)   # about 17-31 KiB as MP4 / WebM / GIF
limited 8 mp4 "$NUTATE" render direct -o out.mp4 "${v[@]}"
limited 8 webm "$NUTATE" render direct -o out.webm "${v[@]}"
limited 8 gif "$NUTATE" render direct -o out.gif "${v[@]}"
limited 16 png "$NUTATE" still direct -o out.png --width 640 --height 360 --quiet          # ~63 KiB
# Under the sanitizer build's EGL backend, LeakSanitizer's own tracer crashes at exit in this one
# case, reading a dynamic-TLS entry of the main thread that points nowhere ("Tracer caught signal
# 11", "DTLS 11 at 0xe60-..."); nutate itself exits 3 with nothing left (OSMesa, or EGL with the
# leak check off, pass). So this process alone runs without the leak check; its exit status and
# leftovers are checked as for the others. Cause not found yet (the closing note says so).
limited 16 sequence env ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  "$NUTATE" render direct -o 'f_%02d.png' --width 640 --height 360 --fps 2 --duration 2 --quiet
limited 64 csv "$NUTATE" simulate retrograde -o out.csv --rate 1000 --duration 5 --quiet   # ~1.5 MiB
# 960 frames of 16 x 16: the MD5 lines (~75 KiB) outgrow the limit, the MP4 (~32 KiB) does not
limited 48 framemd5 "$NUTATE" render direct -o out.mp4 --framemd5 out.md5 --width 16 --height 16 --fps 240 --duration 4 --quiet
limited 32 svg "$NUTATE" plot retrograde -o out.svg --quiet                                 # ~210 KiB
limited 16 pdf "$NUTATE" plot retrograde -o out.pdf --quiet                                 # ~46 KiB
exit $fail
