#!/usr/bin/env bash
# The two GL backends (docs/rendering.md) on llvmpipe give the same bytes: every preset's still
# (320x180 at t = 2 s, the golden tests' frame) is byte-identical under --gl osmesa and --gl egl,
# and a short `render --framemd5` gives identical checksum files. Both are the same Mesa
# llvmpipe behind two context APIs, so any difference would be ours (a context attribute, a
# default state the renderer leaves unset), and the expected difference is zero bytes.
# Also: the choice (--gl, NUTATE_GL, auto) and its errors: an unknown NUTATE_GL or --gl is a usage
# error (exit 2) naming it, with no output left; a backend that gives no context is exit 3 naming
# it; with neither, one message names both. With OSMesa hidden from the loader
# (NUTATE_OSMESA_LIBRARY=/nonexistent), auto renders through EGL, maps no libOSMesa at all
# (LD_DEBUG=files), and gives the same bytes; with EGL hidden (NUTATE_EGL_LIBRARY), auto falls
# back to OSMesa the same way.
# LIBGL_ALWAYS_SOFTWARE=1 keeps Mesa's EGL on llvmpipe on a machine with a GPU; the comparisons
# are skipped (exit 77) where either backend gives no llvmpipe context (e.g. the CI step that runs
# the suite with OSMesa hidden), the error cases run everywhere.
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
export LIBGL_ALWAYS_SOFTWARE=1
unset NUTATE_GL

# expect WANT_RC NAME PATTERN ARGS...: `nutate ARGS` exits WANT_RC and its stderr matches PATTERN.
expect() {
    local want=$1 name=$2 pattern=$3; shift 3
    set +e; "$NUTATE" "$@" > "$name.out" 2> "$name.err"; local rc=$?; set -e
    if [ $rc -ne "$want" ] || ! grep -Eq "$pattern" "$name.err"; then
        echo "FAILED: $name: exit $rc (want $want), stderr: $(head -2 "$name.err") (want /$pattern/)"; fail=1
    else
        echo "ok   $name: exit $rc: $(head -1 "$name.err")"
    fi
}

# ---- the choice and its errors (no context needed)
NUTATE_GL=bogus expect 2 env-still 'NUTATE_GL.*bogus' still retrograde -o bogus.png --quiet
NUTATE_GL=bogus expect 2 env-render 'NUTATE_GL.*bogus' render retrograde --duration 0.2 -o bogus.mp4 --quiet
NUTATE_GL=bogus expect 2 env-info 'NUTATE_GL.*bogus' info --gl
expect 2 flag-still '\-\-gl.*vulkan' still retrograde --gl vulkan -o bogus.png --quiet
for f in bogus.png bogus.mp4; do
    [ ! -e "$f" ] || { echo "FAILED: $f left behind by a usage error"; fail=1; }
done
# plot draws no GL: NUTATE_GL is not its business.
NUTATE_GL=bogus "$NUTATE" plot retrograde -o plot.svg || { echo "FAILED: plot with NUTATE_GL=bogus"; fail=1; }
# Neither library: exit 3, both named, nothing written.
NUTATE_OSMESA_LIBRARY=/nonexistent NUTATE_EGL_LIBRARY=/nonexistent \
    expect 3 neither 'EGL.*libEGL.*OSMesa.*libOSMesa' still retrograde -o none.png --quiet
[ ! -e none.png ] || { echo "FAILED: none.png left behind"; fail=1; }
NUTATE_OSMESA_LIBRARY=/nonexistent expect 3 osmesa-hidden 'OSMesa.*NUTATE_OSMESA_LIBRARY' still retrograde --gl osmesa -o none.png --quiet
NUTATE_EGL_LIBRARY=/nonexistent expect 3 egl-hidden 'EGL.*NUTATE_EGL_LIBRARY' info --gl egl

# ---- info --gl names the backend it used, for each backend this machine has
have=0
for b in osmesa egl; do
    if ! "$NUTATE" info --gl "$b" > "info-$b.txt" 2> "info-$b.err"; then
        echo "no $b context here: $(head -1 "info-$b.err")"; continue
    fi
    if grep -q "^backend  *$b\$" "info-$b.txt"; then echo "ok   info --gl $b names $b"; else
        echo "FAILED: info --gl $b: $(cat "info-$b.txt")"; fail=1; fi
    grep -q '^renderer .*llvmpipe' "info-$b.txt" && have=$((have + 1))
done
# The rest compares the two: both must be llvmpipe here.
if [ $have -ne 2 ]; then
    echo "skip: the comparisons need both backends on llvmpipe"; [ $fail -eq 0 ] && exit 77; exit $fail
fi

# Auto is EGL; NUTATE_GL when set.
"$NUTATE" info --gl | grep -q '^backend  *egl (auto)$' || { echo "FAILED: info --gl (auto) is not egl"; fail=1; }
NUTATE_GL=osmesa "$NUTATE" info --gl | grep -q '^backend  *osmesa$' || { echo "FAILED: NUTATE_GL=osmesa info --gl"; fail=1; }
"$NUTATE" info --gl=osmesa --json | /usr/bin/python3 -c '
import json, sys
g = json.load(sys.stdin)["gl"]
assert g["asked"] == "osmesa" and g["backend"] == "osmesa", g
assert "llvmpipe" in g["renderer"] and g["version"].startswith(("3.3", "4.")), g
' || { echo "FAILED: info --gl=osmesa --json"; fail=1; }
# --gl wins over NUTATE_GL.
NUTATE_GL=osmesa "$NUTATE" info --gl egl | grep -q '^backend  *egl$' || { echo "FAILED: --gl egl under NUTATE_GL=osmesa"; fail=1; }

# ---- identical bytes: every preset's still
n=0
for p in $("$NUTATE" presets | awk '{print $1}'); do
    t=2; case $p in rw-*) t=0.2 ;; esac   # the 0.3 s reaction-wheel presets (tests/golden/golden.cmake)
    for b in osmesa egl; do
        "$NUTATE" still "$p" -t $t --width 320 --height 180 --quiet --gl "$b" -o "$p.$b.png"
    done
    if cmp -s "$p.osmesa.png" "$p.egl.png"; then
        n=$((n + 1))
    else
        echo "FAILED: $p: the stills differ: $("$NUTATE" compare "$p.osmesa.png" "$p.egl.png" --max-diff 0 2>&1 | head -2)"; fail=1
    fi
done
[ $n -gt 0 ] && echo "ok   $n presets: osmesa and egl stills byte-identical"

# ---- identical --framemd5 for a short render (10 frames of two panes)
for b in osmesa egl; do
    NUTATE_GL=$b "$NUTATE" render direct-vs-retrograde --duration 1 --fps 10 --width 320 --height 180 --quiet \
        --framemd5 "frames.$b.md5" -o "r.$b.mp4"
done
frames=$(grep -vc '^#' frames.egl.md5 || true)
if [ "$frames" -lt 10 ] || ! cmp -s frames.osmesa.md5 frames.egl.md5; then
    echo "FAILED: render --framemd5: $frames frames; $(diff frames.osmesa.md5 frames.egl.md5 | head -3)"; fail=1
else
    echo "ok   render --framemd5: $frames frames identical"
fi
# The frames do change over the run (the checksums compare something).
[ "$(grep -v '^#' frames.egl.md5 | awk '{print $NF}' | sort -u | wc -l)" -gt 5 ] || { echo "FAILED: frames do not change"; fail=1; }

# ---- OSMesa hidden: auto is EGL, no libOSMesa mapped, the same bytes
set +e
NUTATE_OSMESA_LIBRARY=/nonexistent LD_DEBUG=files "$NUTATE" still retrograde -t 2 --width 320 --height 180 --quiet \
    -o hidden.png 2> hidden.ld
rc=$?
set -e
if [ $rc -ne 0 ] || grep -q 'file=libOSMesa' hidden.ld || ! grep -q 'file=libEGL' hidden.ld || ! cmp -s hidden.png retrograde.osmesa.png; then
    echo "FAILED: OSMesa hidden: exit $rc; libOSMesa mapped: $(grep -c 'file=libOSMesa' hidden.ld || true)"; fail=1
else
    echo "ok   OSMesa hidden: rendered through EGL, no libOSMesa mapped, same bytes"
fi
# ---- EGL hidden: auto falls back to OSMesa, no libEGL mapped, the same bytes
set +e
NUTATE_EGL_LIBRARY=/nonexistent LD_DEBUG=files "$NUTATE" still retrograde -t 2 --width 320 --height 180 --quiet \
    -o hidden-egl.png 2> hidden-egl.ld
rc=$?
set -e
if [ $rc -ne 0 ] || grep -q 'file=libEGL' hidden-egl.ld || ! grep -q 'file=libOSMesa' hidden-egl.ld ||
   ! cmp -s hidden-egl.png retrograde.egl.png; then
    echo "FAILED: EGL hidden: exit $rc; libEGL mapped: $(grep -c 'file=libEGL' hidden-egl.ld || true)"; fail=1
else
    echo "ok   EGL hidden: auto rendered through OSMesa, no libEGL mapped, same bytes"
fi
exit $fail
