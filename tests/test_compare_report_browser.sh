#!/usr/bin/env bash
# The compare report in a real browser: nutate renders a frame and the same frame without its h
# arrow (a failed pair), the frame against itself (a passed pair), and two short videos with
# one frame replaced (a failed video pair); `nutate compare --report` writes the report, and
# Debian's headless Chromium (driven by puppeteer-core, tests/compare_report_browser.js) opens
# it from file:// and checks: every image has loaded (naturalWidth > 0), the failed pairs come
# first, no request leaves file://, zoom, slider and blink work, the console shows no error.
# The screenshot stays in the build tree: test-artifacts/compare_report.png.
# Needs chromium and the npm packages of package-lock.json (scripts/bootstrap installs both);
# without puppeteer-core the test says so and is skipped (exit 77), never passed.
set -euo pipefail
: "${NUTATE:?}" "${NUTATE_SOURCE_DIR:?}" "${NUTATE_BUILD_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
if [ ! -d "$NUTATE_SOURCE_DIR/node_modules/puppeteer-core" ] || [ ! -x /usr/bin/chromium ]; then
    echo "SKIPPED: puppeteer-core (npm ci) or /usr/bin/chromium is missing: run scripts/bootstrap"
    exit 77
fi
nt_workdir
fail=0
art="$NUTATE_BUILD_DIR/test-artifacts"
mkdir -p "$art" exp act
"$NUTATE" still retrograde -t 2 --width 320 --height 180 -o exp/attitude.png --quiet
"$NUTATE" still retrograde -t 2 --width 320 --height 180 --set view.show_h=false -o act/attitude.png --quiet
cp exp/attitude.png exp/same.png && cp exp/attitude.png act/same.png
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=96x64:rate=10:duration=2" -c:v ffv1 -pix_fmt rgb24 exp/clip.mkv
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=96x64:rate=10:duration=2" \
    -vf "drawbox=x=10:y=10:w=30:h=20:color=red:t=fill:enable='eq(n,12)'" -c:v ffv1 -pix_fmt rgb24 act/clip.mkv
set +e
"$NUTATE" compare exp act --max-rmse 0.25 --min-ssim 0.9999 --report report --junit "$art/compare_report.xml" > run.out 2>&1
rc=$?
set -e
nt_check '[ $rc -eq 1 ]' "nutate compare: two pairs fail, exit $rc"
cp run.out "$art/compare_report.txt"
rm -rf "$art/compare_report" && cp -r report "$art/compare_report"
node "$NUTATE_SOURCE_DIR/tests/compare_report_browser.js" report/index.html "$art/compare_report.png" "$W/profile" || fail=1
nt_check '[ -s "$art/compare_report.png" ]' "screenshot kept: $art/compare_report.png"
exit $fail
