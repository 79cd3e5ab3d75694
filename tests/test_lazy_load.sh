#!/usr/bin/env bash
# OSMesa, EGL and FFmpeg are dlopen'ed only by the verbs that need them (backend_osmesa.c,
# backend_egl.c, av_api.c): under LD_DEBUG=files (the dynamic loader lists every object it maps,
# linked or dlopen'ed), --version, presets, info, simulate and compare on PNGs map none of them
# (nor LLVM, which both GL libraries bring); still maps the GL library of its backend and no
# FFmpeg: EGL and not OSMesa for --gl egl and for auto (EGL first), OSMesa and not EGL for
# --gl osmesa; compare on videos maps FFmpeg but no GL. The mapping cases are the controls:
# they prove the loader's log names the libraries as the patterns expect, so the absences can
# fail. A backend the machine cannot give (the suite run with OSMesa hidden, .ci/run) is skipped
# with a line saying so.
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
OSM='file=libOSMesa'
EGL='file=libEGL'
LLVM='file=libLLVM'
AV='file=libav(codec|format|util)|file=libswscale'

# loaded NAME WANT_OSMESA WANT_EGL WANT_AV ARGS...: runs `nutate ARGS` under LD_DEBUG=files (log
# in NAME.ld); WANT_* is 1 when the libraries must appear, 0 when they must not. LLVM must
# appear exactly when a GL library does.
loaded() {
    local name=$1 want_osm=$2 want_egl=$3 want_av=$4; shift 4
    set +e; LD_DEBUG=files "$NUTATE" "$@" > "$name.out" 2> "$name.ld"; local rc=$?; set -e
    if [ $rc -gt 1 ]; then echo "FAILED: $name: exit $rc: $(grep -v '^ *[0-9]*:' "$name.ld" | head -3)"; fail=1; return; fi
    local osm=0 egl=0 llvm=0 av=0 want_llvm=0
    grep -Eq "$OSM" "$name.ld" && osm=1
    grep -Eq "$EGL" "$name.ld" && egl=1
    grep -Eq "$LLVM" "$name.ld" && llvm=1
    grep -Eq "$AV" "$name.ld" && av=1
    [ "$want_osm" -eq 1 ] || [ "$want_egl" -eq 1 ] && want_llvm=1
    if [ $osm -ne "$want_osm" ] || [ $egl -ne "$want_egl" ] || [ $llvm -ne $want_llvm ] || [ $av -ne "$want_av" ]; then
        echo "FAILED: $name: OSMesa mapped: $osm (want $want_osm), EGL: $egl (want $want_egl)," \
             "LLVM: $llvm (want $want_llvm), FFmpeg: $av (want $want_av)"
        grep -E "$OSM|$EGL|$LLVM|$AV" "$name.ld" | head -5
        fail=1
    else
        echo "ok   $name: OSMesa $osm, EGL $egl, LLVM $llvm, FFmpeg $av"
    fi
}

# can BACKEND: whether this machine gives a context through BACKEND.
can() { NUTATE_GL= "$NUTATE" info --gl "$1" > /dev/null 2>&1; }

export NUTATE_GL=  # auto unless a case says otherwise
loaded version 0 0 0 --version
loaded presets 0 0 0 presets
loaded info 0 0 0 info retrograde --json
loaded simulate 0 0 0 simulate retrograde --duration 1 -o sim.csv
still=(still retrograde -t 2 --width 64 --height 48 --quiet)
if can egl; then
    loaded still-auto 0 1 0 "${still[@]}" -o a.png
    loaded still-egl 0 1 0 "${still[@]}" --gl egl -o e.png
else
    echo "skip still-auto, still-egl: no EGL context here ($(NUTATE_GL= "$NUTATE" info --gl egl 2>&1 | head -1))"
    "$NUTATE" "${still[@]}" -o a.png
fi
if can osmesa; then
    loaded still-osmesa 1 0 0 "${still[@]}" --gl osmesa -o o.png
else
    echo "skip still-osmesa: no OSMesa context here ($(NUTATE_GL= "$NUTATE" info --gl osmesa 2>&1 | head -1))"
fi
"$NUTATE" still retrograde -t 2.1 --width 64 --height 48 -o b.png --quiet
loaded compare-png 0 0 0 compare a.png b.png
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=32x24:rate=10:duration=0.3" -c:v ffv1 -pix_fmt rgb24 v.mkv
loaded compare-video 0 0 1 compare v.mkv v.mkv
exit $fail
