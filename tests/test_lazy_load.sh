#!/usr/bin/env bash
# OSMesa and FFmpeg are dlopen'ed only by the verbs that need them (backend_osmesa.c, av_api.c):
# under LD_DEBUG=files (the dynamic loader lists every object it maps, linked or dlopen'ed),
# --version, presets, info, simulate and compare on PNGs map neither; still maps OSMesa but no
# FFmpeg; compare on videos maps FFmpeg but no OSMesa. The two last are the controls: they prove
# the loader's log names the libraries as the patterns expect, so the absences can fail.
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
GL='file=libOSMesa|file=libLLVM'
AV='file=libav(codec|format|util)|file=libswscale'

# loaded NAME WANT_GL WANT_AV ARGS...: runs `nutate ARGS` under LD_DEBUG=files (log in NAME.ld);
# WANT_* is 1 when the libraries must appear, 0 when they must not.
loaded() {
    local name=$1 want_gl=$2 want_av=$3; shift 3
    set +e; LD_DEBUG=files "$NUTATE" "$@" > "$name.out" 2> "$name.ld"; local rc=$?; set -e
    if [ $rc -gt 1 ]; then echo "FAILED: $name: exit $rc: $(grep -v '^ *[0-9]*:' "$name.ld" | head -3)"; fail=1; return; fi
    local gl=0 av=0
    grep -Eq "$GL" "$name.ld" && gl=1
    grep -Eq "$AV" "$name.ld" && av=1
    if [ $gl -ne "$want_gl" ] || [ $av -ne "$want_av" ]; then
        echo "FAILED: $name: OSMesa/LLVM mapped: $gl (want $want_gl), FFmpeg mapped: $av (want $want_av)"
        grep -E "$GL|$AV" "$name.ld" | head -5
        fail=1
    else
        echo "ok   $name: OSMesa $gl, FFmpeg $av"
    fi
}

loaded version 0 0 --version
loaded presets 0 0 presets
loaded info 0 0 info retrograde --json
loaded simulate 0 0 simulate retrograde --duration 1 -o sim.csv
loaded still 1 0 still retrograde -t 2 --width 64 --height 48 -o a.png --quiet
"$NUTATE" still retrograde -t 2.1 --width 64 --height 48 -o b.png --quiet
loaded compare-png 0 0 compare a.png b.png
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=32x24:rate=10:duration=0.3" -c:v ffv1 -pix_fmt rgb24 v.mkv
loaded compare-video 0 1 compare v.mkv v.mkv
exit $fail
