#!/usr/bin/env bash
# nutate export -o run.html in a real browser: Debian's headless chromium, driven by
# puppeteer-core (npm, pinned), opens the page from file:// with every fetch refused
# (tests/export/browser.mjs) and checks:
#   - no console error, no failed request, nothing fetched;
#   - at #t=4, window.nutate.state()'s quaternion equals `nutate simulate`'s CSV row at t = 4
#     to 1e-6, and the hull node's (the glTF animation's slerp) to 1e-4 rad; so for a
#     composite's second pane (#pane=1);
#   - the 3-D view alone (#overlay=0) against `nutate still -t 4 --no-overlay` of the same size,
#     both with only the hull shown: the hull's pixels overlap, IoU >= 0.90
#     (tests/export/hull_overlap.py); against the still at t = 8 they do not (the check can fail).
# The screenshots, the still and the overlap image stay in $NUTATE_BUILD_DIR/artifacts/export.
# Skipped (77) without node, node_modules/puppeteer-core, chromium or a build with three.js.
set -u
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
chromium=${NUTATE_CHROMIUM:-/usr/bin/chromium}
command -v node >/dev/null && [ -d "$NUTATE_SOURCE_DIR/node_modules/puppeteer-core" ] && [ -x "$chromium" ] \
    || { echo "skipped: no node, node_modules/puppeteer-core (npm ci) or $chromium"; exit 77; }
nt_workdir
fail=0
art="${NUTATE_BUILD_DIR:-.}/artifacts/export"
mkdir -p "$art"
export NUTATE_SOURCE_DIR
W=640 H=360 T=4

nt_run export "$NUTATE" export direct --width $W --height $H -o run.html
if [ $rc -ne 0 ] && grep -q "no three.js" export.err; then echo "skipped: $(cat export.err)"; exit 77; fi
nt_check '[ $rc -eq 0 ]' "export direct -o run.html: exit $rc $(cat export.err)"
size=$(stat -c %s run.html)
echo "run.html: $size bytes"
nt_check '! grep -Eq "(src|href)=\"(https?:)?//" run.html' "run.html: no external script or link"

# The hull alone in both: everything else the page could draw differently is hidden.
only=(--set view.show_h=false --set view.show_omega=false --set view.show_axes=false --set view.show_cones=false
      --set view.show_trace=false --set view.show_labels=false --set view.show_ellipsoid=false)
# Its title would end the page's script blocks if the writer did not escape it.
"$NUTATE" export direct "${only[@]}" --set 'scenario.title=</script><!-- "x" \ é' --width $W --height $H -o hull.html --quiet
# A composite: its second pane (retrograde) picked by the fragment.
"$NUTATE" export direct-vs-retrograde --width $W --height $H -o both.html --quiet
timeout 240 node "$NUTATE_SOURCE_DIR/tests/export/browser.mjs" $T $W $H shots run.html hull.html 'both.html#pane=1' \
    > browser.log 2>&1
brc=$?
grep -v "GPU stall due to ReadPixels" browser.log
nt_check '[ $brc -eq 0 ]' "the three pages load in chromium with no console error and fetch nothing (exit $brc)"
cp shots/run/page.png "$art/page.png" 2>/dev/null
cp shots/console.txt "$art/console.txt" 2>/dev/null

"$NUTATE" simulate direct -o sim.csv --quiet
"$NUTATE" simulate retrograde -o retro.csv --quiet
for pair in "sim.csv shots/run/state.json 0" "retro.csv shots/both/state.json 1"; do
set -- $pair
/usr/bin/python3 - "$1" "$2" $T "$3" <<'PY' || fail=1
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t = float(sys.argv[3])
row = next(r for r in rows if abs(float(r['t']) - t) < 1e-12)
q = [float(row[k]) for k in ('qw', 'qx', 'qy', 'qz')]
w = [float(row[k]) for k in ('wx', 'wy', 'wz')]
st = json.load(open(sys.argv[2]))
dq = max(abs(a - b) for a, b in zip(st['q'], q))
dw = max(abs(a - b) for a, b in zip(st['omega'], w))
def angle(a, b):  # of the rotation between unit quaternions (w, x, y, z), well-conditioned near 0
    na, nb = math.sqrt(sum(x * x for x in a)), math.sqrt(sum(x * x for x in b))
    a, b = [x / na for x in a], [x / nb for x in b]
    w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
    v = [a[0] * b[1] - b[0] * a[1] - (a[2] * b[3] - a[3] * b[2]),
         a[0] * b[2] - b[0] * a[2] - (a[3] * b[1] - a[1] * b[3]),
         a[0] * b[3] - b[0] * a[3] - (a[1] * b[2] - a[2] * b[1])]
    return 2 * math.atan2(math.sqrt(sum(x * x for x in v)), abs(w))
ang = angle(st['hull'], q)
ok = abs(st['t'] - t) < 1e-12 and dq <= 1e-6 and dw <= 1e-6 and ang <= 1e-4 and not st['playing'] \
    and st['pane'] == int(sys.argv[4])
print(f"{'ok  ' if ok else 'FAILED:'} {sys.argv[2]}: state() at t={st['t']}, pane {st['pane']}: |q - csv| {dq:.2e}"
      f" (<= 1e-6), |omega - csv| {dw:.2e}, hull node {ang:.2e} rad from csv (<= 1e-4), paused {not st['playing']}")
sys.exit(0 if ok else 1)
PY
done

# The page's 3-D view against nutate's still, the hull alone in both.
"$NUTATE" still direct "${only[@]}" -t $T --width $W --height $H --no-overlay -o still.png --quiet
"$NUTATE" still direct "${only[@]}" -t 8 --width $W --height $H --no-overlay -o still8.png --quiet
/usr/bin/python3 "$NUTATE_SOURCE_DIR/tests/export/hull_overlap.py" still.png shots/hull/clean.png --out overlap.png > overlap.txt
orc=$?
nt_check '[ $orc -eq 0 ]' "page vs still at t=$T: $(cat overlap.txt)"
/usr/bin/python3 "$NUTATE_SOURCE_DIR/tests/export/hull_overlap.py" still8.png shots/hull/clean.png > overlap8.txt
orc8=$?
nt_check '[ $orc8 -ne 0 ]' "page at t=$T vs still at t=8 differ: $(cat overlap8.txt)"
"$NUTATE" still direct -t $T --width $W --height $H -o still_full.png --quiet
cp still.png "$art/still_hull.png"; cp still_full.png "$art/still.png"; cp shots/hull/clean.png "$art/page_hull.png"
cp overlap.png "$art/overlap.png"; cp overlap.txt "$art/overlap.txt"
echo "artifacts: $art"
exit $fail
