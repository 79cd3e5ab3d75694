#!/usr/bin/env bash
# The default image-test tolerances (cmake/NutateImageTest.cmake, docs/compare.md) are right:
# they FAIL for real regressions — a body rotated by 1 degree about its spin axis, a missing
# h arrow, a title with one wrong digit — on two presets at 320x180, t = 2 s. (That they PASS
# across llvmpipe's CPU paths and thread counts is the golden_*_sse41 / _threads1 tests' job.)
set -euo pipefail
: "${NUTATE:?}" "${NUTATE_SOURCE_DIR:?}"
mod="$NUTATE_SOURCE_DIR/cmake/NutateImageTest.cmake"
rmse=$(sed -n 's/^ *set(NUTATE_IMAGE_TEST_DEFAULT_MAX_RMSE \([0-9.]*\))$/\1/p' "$mod")
ssim=$(sed -n 's/^ *set(NUTATE_IMAGE_TEST_DEFAULT_MIN_SSIM \([0-9.]*\))$/\1/p' "$mod")
[ -n "$rmse" ] && [ -n "$ssim" ] || { echo "FAILED: cannot read the defaults from $mod"; exit 1; }
echo "defaults: --max-rmse $rmse --min-ssim $ssim"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fail=0
st() { "$NUTATE" still "$1" -t 2 --width 320 --height 180 --quiet -o "$W/$2.png" "${@:3}"; }
# expect RC NAME: compare base with NAME under the defaults
expect() {
    set +e
    "$NUTATE" compare "$W/base.png" "$W/$2.png" --max-rmse "$rmse" --min-ssim "$ssim" --json > "$W/$2.json"
    local rc=$?
    set -e
    local summary
    summary=$(/usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print('rmse %.4f ssim %.7f max_diff %d' % (d['rmse'], d['ssim'], d['max_diff']))" "$W/$2.json")
    if [ $rc -ne "$1" ]; then echo "FAILED: $3: exit $rc, want $1 ($summary)"; fail=1; else echo "ok   $3: exit $rc ($summary)"; fi
}
for preset in retrograde dzhanibekov; do
    # The spin axis: z for the cylinder, y (the intermediate axis) for the Dzhanibekov box. A
    # rotation of the whole motion about h is invisible by design (the camera frames h).
    axis="0 0 1"; [ $preset = dzhanibekov ] && axis="0 1 0"
    title="scenario.title=Run 1234 of $preset"
    st $preset base --set "$title"
    st $preset same --set "$title"
    st $preset rot --set "$title" --set "initial.euler_deg=$axis" --set initial.euler_sequence=123
    st $preset noh --set "$title" --set view.show_h=false
    st $preset digit --set "scenario.title=Run 1235 of $preset"
    expect 0 same "$preset: the same render passes"
    expect 1 rot "$preset: body rotated by 1 degree fails"
    expect 1 noh "$preset: missing h arrow fails"
    expect 1 digit "$preset: one wrong digit in the title fails"
done
exit $fail
