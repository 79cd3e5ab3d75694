# nutate info --json events, [caption.N] and [view] plots from the command line: events always
# present and in time order; Explorer I's 45 deg event where the CSV's nutation column passes
# 45 deg; bad captions and panels exit 2 with file:line: key: why; a scenario's caption is on
# the still's frame only within its window.
set -eu
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
fail=0
nt_workdir
py=/usr/bin/python3

# Events: a list in every info --json, empty for a stable spin, the flips of dzhanibekov.
"$NUTATE" info retrograde --json > r.json
"$NUTATE" info dzhanibekov --json > d.json
"$NUTATE" info explorer1 --json > e.json
$py - <<'PY' || fail=1
import json
r = json.load(open("r.json")); d = json.load(open("d.json")); e = json.load(open("e.json"))
ok = True
def check(c, what):
    global ok
    print(("ok   " if c else "FAILED: ") + what)
    ok = ok and c
check(r["events"] == [], "retrograde: events is an empty list")
k = [x["kind"] for x in d["events"]]
check(k == ["flip"] * 5, "dzhanibekov: five flips (%s)" % k)
t = [x["t"] for x in d["events"]]
check(t == sorted(t), "dzhanibekov: in time order")
gaps = [b - a for a, b in zip(t, t[1:])]
check(max(gaps) - min(gaps) < 1e-6, "dzhanibekov: flips a half period apart (%s)" % gaps)
check(all(x["text"] == "spin axis crosses the separatrix" for x in d["events"]), "flip text")
check([x["kind"] for x in e["events"]] == ["nutation_45", "flat_spin"], "explorer1: nutation_45 then flat_spin")
raise SystemExit(0 if ok else 1)
PY

# Explorer I: the 45 deg event lies where the CSV's nutation column (rad) crosses 45 deg.
"$NUTATE" simulate explorer1 --rate 20 -o e.csv --quiet
$py - <<'PY' || fail=1
import csv, json, math
rows = list(csv.DictReader(open("e.csv")))
t = [float(r["t"]) for r in rows]; nu = [float(r["nutation"]) for r in rows]
q = math.radians(45)
i = next(i for i in range(1, len(nu)) if nu[i - 1] < q <= nu[i])
lin = t[i - 1] + (q - nu[i - 1]) / (nu[i] - nu[i - 1]) * (t[i] - t[i - 1])
ev = next(x for x in json.load(open("e.json"))["events"] if x["kind"] == "nutation_45")
# The CSV at 20 Hz: linear interpolation is good to the curvature's share of 0.05 s.
ok = abs(ev["t"] - lin) < 1e-3
print(("ok   " if ok else "FAILED: ") + "explorer1: 45 deg at %.6f s, CSV crosses at %.6f s" % (ev["t"], lin))
raise SystemExit(0 if ok else 1)
PY

# Bad captions and panels: exit 2, file:line: key: why, nothing written.
cat > cap.ini <<'INI'
[scenario]
duration = 10
[body]
mass = 1
[initial]
omega = 0 0 1
[caption.1]
t = 12
text = too late
INI
expect_error() {
    local want=$1; shift
    set +e; "$NUTATE" still "$@" -o out.png > err.txt 2>&1; local rc=$?; set -e
    if [ $rc -eq 2 ] && grep -qF -- "$want" err.txt && [ ! -e out.png ]; then echo "ok   error: $want"
    else echo "FAILED: want exit 2 and '$want', got $rc: $(cat err.txt)"; fail=1; fi
}
expect_error "cap.ini:8: caption.1.t: must be within the run, 0..10 s (got 12)" cap.ini
expect_error "--set: caption.1.text: must not be empty" cap.ini --set caption.1.t=1 --set caption.1.text=
expect_error "caption.1.text: not valid UTF-8" cap.ini --set caption.1.t=1 --set "caption.1.text=$(printf 'a\xffb')"
expect_error "wheel.1.max_speed_rpm: 10 rpm: the wheel starts at 12000 rpm, at or above it" dual-spin --set wheel.1.max_speed_rpm=10
expect_error "caption.2.t: missing" cap.ini --set caption.1.t=1 --set caption.2.text=x
expect_error "view.plots: 'omgea' is not a panel" cap.ini --set caption.1.t=1 --set view.plots=omgea
expect_error "view.plots: attitude needs an [orbit]" cap.ini --set caption.1.t=1 --set view.plots=attitude

# A caption at t = 2 s: the frame differs from the uncaptioned one at 2.5 s only.
for t in 1.9 2.5 6; do
    "$NUTATE" still retrograde -t $t --width 480 --height 270 -o plain_$t.png --quiet
    "$NUTATE" still retrograde -t $t --width 480 --height 270 --set caption.1.t=2 \
        --set "caption.1.text=ω circles the spin axis" -o cap_$t.png --quiet
done
compare_expect 0 "caption before its time" plain_1.9.png cap_1.9.png
compare_expect 1 "caption within its window" plain_2.5.png cap_2.5.png
compare_expect 0 "caption after its window" plain_6.png cap_6.png

expect_error "caption.1.position: 'middle' is not one of: bottom top center" cap.ini --set caption.1.t=1 \
    --set caption.1.position=middle
expect_error "caption.1.duration: must be 0 (the default hold) to 1e9 s (got -1)" cap.ini --set caption.1.t=1 \
    --set caption.1.duration=-1

# A quick look with --duration shorter than the file's captions: those past it are dropped with
# one warning (here two of three), not refused.
cat > late.ini <<'INI'
[scenario]
duration = 10
[body]
mass = 1
[initial]
omega = 0 0 1
[caption.1]
t = 1
text = early
position = top
duration = 4
[caption.2]
t = 6
text = late
[caption.3]
t = 8
text = later
INI
set +e; "$NUTATE" still late.ini --duration 2 -t 1.5 --width 320 --height 180 -o late.png --quiet 2> late.err; rc=$?
set -e
n_warn=$(grep -c "warning: late.ini: --duration 2 s drops 2 captions after it (the first at 6 s)" late.err || true)
n_lines=$(wc -l < late.err)
if [ "$rc" -eq 0 ] && [ "$n_warn" -eq 1 ] && [ "$n_lines" -eq 1 ] && [ -s late.png ]; then
    echo "ok   --duration 2 drops the two later captions with one warning"
else echo "FAILED: --duration 2: exit $rc, $n_warn warnings in $n_lines lines: $(cat late.err)"; fail=1; fi
exit $fail
