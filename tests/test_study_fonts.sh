#!/usr/bin/env bash
# Fonts come through fontconfig (src/core/fonts.c), for the overlay and the figures alike: with
# a fontconfig that knows no font, plot and still fail with one clear message (exit 2) and leave
# nothing at the output path, where a toy-font fallback would have drawn something else; with
# --no-overlay the still needs no font and is written.
set -u
: "${NUTATE:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/fonts.conf" <<XML
<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "fonts.dtd">
<fontconfig><cachedir>$tmp/cache</cachedir></fontconfig>
XML
fail=0
check() { # name, expected rc, output, command...
    local name=$1 want=$2 out=$3; shift 3
    FONTCONFIG_FILE="$tmp/fonts.conf" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ "$rc" != "$want" ]; then echo "FAILED $name: exit $rc, want $want"; cat "$tmp/err"; fail=1; return; fi
    if [ "$want" != 0 ]; then
        grep -q "no font found through fontconfig" "$tmp/err" || { echo "FAILED $name: message"; cat "$tmp/err"; fail=1; }
        [ ! -e "$out" ] || { echo "FAILED $name: $out left behind"; fail=1; }
    else
        [ -s "$out" ] || { echo "FAILED $name: $out not written"; fail=1; }
    fi
    echo "ok   $name"
}
check "plot without fonts" 2 "$tmp/p.png" "$NUTATE" plot direct -o "$tmp/p.png"
check "still without fonts" 2 "$tmp/s.png" "$NUTATE" still direct --width 160 --height 90 -o "$tmp/s.png"
check "still --no-overlay needs none" 0 "$tmp/n.png" "$NUTATE" still direct --no-overlay --width 160 --height 90 -o "$tmp/n.png"
exit $fail
