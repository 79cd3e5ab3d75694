#!/usr/bin/env bash
# NUTATE_GL_DEVICE (docs/rendering.md): which EGL device draws, and `info --gl` naming it.
# A value that names no kind of device is a usage error (exit 2) naming it, with nothing written;
# a device that is not there (hardware where there is no GPU, a number past the last device, a
# /dev/dri file no device has) is exit 3 naming the devices there are, with no fallback to OSMesa
# and nothing written; `info --gl` prints a device line and --json a "device" field; auto with
# LIBGL_ALWAYS_SOFTWARE set says so. On a machine with no hardware device: auto is the surfaceless
# platform, and `software` (Mesa's software device: llvmpipe by another EGL door) gives a still
# byte-identical to auto's. On one with a GPU, `hardware` must name a hardware device.
set -euo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
unset NUTATE_GL LIBGL_ALWAYS_SOFTWARE

# expect WANT_RC NAME PATTERN ARGS...: `nutate ARGS` exits WANT_RC and its stderr matches PATTERN.
expect() {
    local want=$1 name=$2 pattern=$3; shift 3
    set +e; "$NUTATE" "$@" > "$name.out" 2> "$name.err"; local rc=$?; set -e
    if [ $rc -ne "$want" ] || ! grep -Eq "$pattern" "$name.err"; then
        bad "$name: exit $rc (want $want), stderr: $(head -2 "$name.err") (want /$pattern/)"
    else
        ok "$name: exit $rc: $(head -1 "$name.err")"
    fi
}

for v in bogus -1 "1 " 1x gpu; do
    NUTATE_GL_DEVICE="$v" expect 2 "usage-[$v]" "NUTATE_GL_DEVICE: '$v' names no device" still retrograde -o u.png --quiet
done
NUTATE_GL_DEVICE=bogus expect 2 usage-info "NUTATE_GL_DEVICE: 'bogus'" info --gl
nt_check '[ ! -e u.png ]' "a usage error leaves no still"

if ! "$NUTATE" info --gl egl > egl.txt 2> egl.err; then
    echo "skip: no EGL context here: $(head -1 egl.err)"; [ $fail -eq 0 ] && exit 77; exit $fail
fi
nt_check 'grep -q "^device  *." egl.txt' "info --gl prints the device: $(grep '^device' egl.txt)"
"$NUTATE" info --gl --json | /usr/bin/python3 -c '
import json, sys
g = json.load(sys.stdin)["gl"]
assert g["device"], g
' && ok "info --gl --json has the device" || bad "info --gl --json: no device"
LIBGL_ALWAYS_SOFTWARE=1 "$NUTATE" info --gl egl > sw.txt
nt_check 'grep -q "^device .*LIBGL_ALWAYS_SOFTWARE" sw.txt || grep -q "^device  *software:" sw.txt' \
    "auto under LIBGL_ALWAYS_SOFTWARE: $(grep '^device' sw.txt)"

# A device that is not there: exit 3, the devices listed, no OSMesa in its place, nothing written.
NUTATE_GL_DEVICE=999 expect 3 no-such-number 'NUTATE_GL_DEVICE=999: no such EGL device.*the devices' \
    still retrograde -o n.png --quiet
NUTATE_GL_DEVICE=/dev/dri/nonexistent expect 3 no-such-path 'NUTATE_GL_DEVICE=/dev/dri/nonexistent' \
    still retrograde -o n.png --quiet
nt_check '[ ! -e n.png ]' "a missing device leaves no still"

if NUTATE_GL_DEVICE=hardware "$NUTATE" info --gl > hw.txt 2> hw.err; then
    nt_check 'grep -q "^device  *hardware: EGL device" hw.txt' "hardware: $(grep '^device' hw.txt)"
    nt_check 'grep -q "^device  *hardware:" egl.txt' "auto prefers the hardware device: $(grep '^device' egl.txt)"
else
    nt_check 'grep -Eq "NUTATE_GL_DEVICE=hardware: no such EGL device.*the devices" hw.err' \
        "no hardware device here: $(head -1 hw.err)"
    nt_check 'grep -q "^device  *EGL surfaceless platform (no hardware EGL device" egl.txt' \
        "auto without a hardware device is the surfaceless platform: $(grep '^device' egl.txt)"
    if NUTATE_GL_DEVICE=software "$NUTATE" info --gl > soft.txt 2>/dev/null; then
        nt_check 'grep -q "^device  *software: EGL device" soft.txt' "software: $(grep '^device' soft.txt)"
        "$NUTATE" still retrograde -t 1 --width 320 --height 180 -o auto.png --quiet
        NUTATE_GL_DEVICE=software "$NUTATE" still retrograde -t 1 --width 320 --height 180 -o soft.png --quiet
        nt_check 'cmp -s auto.png soft.png' "the software device's still is byte-identical to auto's"
    else
        echo "no software EGL device here"
    fi
fi
exit $fail
