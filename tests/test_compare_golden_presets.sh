#!/usr/bin/env bash
# Every preset `nutate presets` lists has a golden baseline in tests/golden/ (so golden_PRESET
# tests exist for all of them), and every baseline is a 320x180 PNG that nutate compare reads.
set -euo pipefail
: "${NUTATE:?}" "${NUTATE_SOURCE_DIR:?}"
fail=0
n=0
for p in $("$NUTATE" presets | awk '{print $1}'); do
    n=$((n + 1))
    b="$NUTATE_SOURCE_DIR/tests/golden/$p.png"
    if [ ! -f "$b" ]; then
        echo "FAILED: no baseline $b (NUTATE_UPDATE_BASELINES=1 ctest -R '^golden_$p\$' makes it)"; fail=1; continue
    fi
    size=$("$NUTATE" compare "$b" "$b" --json | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); print('%dx%d' % (d['width'], d['height']))")
    [ "$size" = 320x180 ] || { echo "FAILED: $b is $size, not 320x180"; fail=1; }
done
[ $n -gt 0 ] || { echo "FAILED: nutate presets listed nothing"; fail=1; }
echo "$n presets checked"
exit $fail
