# Imbalanced wheels from the command line: info's closed-form jitter (JSON and text, absent for
# balanced craft), the step it announces, bad imbalances refused with file:line: key: why and
# exit 2, `nutate plot --panels jitter|attitude-jitter` (and its refusal for a balanced craft,
# nothing left behind), and simulate's CSV with the imbalanced model.
set -eu
: "${NUTATE:?NUTATE must name the nutate binary}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAILED: $1"; fail=1; fi; }

# info --json: jitter present with three-vectors, per wheel, consistent sums
"$NUTATE" info rw-static-imbalance --json > s.json
/usr/bin/python3 - s.json <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
j = d["jitter"]
assert len(j["omega_amplitude"]) == 3 and len(j["attitude_amplitude"]) == 3
assert len(j["wheels"]) == 3
for axis in range(3):
    total = sum(w["omega_amplitude"][axis] for w in j["wheels"])
    assert abs(total - j["omega_amplitude"][axis]) <= 1e-12 * total, (total, j["omega_amplitude"])
    # static only: the total is the static part
    for w in j["wheels"]:
        assert w["dynamic_omega_amplitude"][axis] == 0.0
        assert abs(w["static_omega_amplitude"][axis] - w["omega_amplitude"][axis]) <= 1e-15
# the first-order size s Omega rho / J: 6.7e-7 * 523.6 * 0.03 / 0.03 ~ 3.5e-4 rad/s per wheel
assert 1e-4 < max(j["wheels"][0]["omega_amplitude"]) < 2e-3, j["wheels"][0]
assert j["controlled"] is True and 1e-4 < j["step"] < 1e-2
print("ok   info --json jitter")
PY
"$NUTATE" info retrograde --json > r.json
check "no jitter for a balanced craft" "! grep -q '\"jitter\"' r.json"
"$NUTATE" info rw-dynamic-imbalance > d.txt
check "info text: jitter section" "grep -q 'Imbalance jitter' d.txt && grep -q 'integration step' d.txt"

# bad imbalances: file:line: key: why, exit 2
cat > bad.ini <<'INI'
[wheel.1]
axis = 0 0 1
mass = 0.1
axial_inertia = 1e-4
transverse_inertia = 1e-4
static_imbalance = 0.01
INI
set +e
"$NUTATE" info bad.ini > /dev/null 2> bad.err; rc=$?
set -e
check "CM outside the wheel: exit 2" "[ $rc -eq 2 ] && grep -q '^nutate: bad.ini:6: wheel.1.static_imbalance: .*outside the wheel' bad.err"
sed -i -e 's/^static_imbalance = 0.01/dynamic_imbalance = 7e-5/' -e 's/^axial_inertia = 1e-4/axial_inertia = 1.67e-4/' bad.ini
set +e
"$NUTATE" info bad.ini > /dev/null 2> bad.err; rc=$?
set -e
check "tilted inertia impossible: exit 2" "[ $rc -eq 2 ] && grep -q '^nutate: bad.ini:6: wheel.1.dynamic_imbalance: .*impossible' bad.err"

printf '[wheel.1]\nmass = 0\nstatic_imbalance = 1e-7\n' > massless.ini
set +e
"$NUTATE" info massless.ini > /dev/null 2> m.err; rc=$?
set -e
check "offset CM on a massless wheel: exit 2" "[ $rc -eq 2 ] && grep -q '^nutate: massless.ini:3: wheel.1.static_imbalance: .*mass > 0' m.err"

# plot panels
"$NUTATE" plot rw-static-imbalance --panels jitter,attitude-jitter --duration 0.05 -o j.svg --quiet
check "plot --panels jitter,attitude-jitter writes an SVG" "[ -s j.svg ] && grep -q 'svg' j.svg"
set +e
"$NUTATE" plot retrograde --panels jitter -o none.png 2> none.err; rc=$?
set -e
check "plot --panels jitter on a balanced craft: exit 2, no file" "[ $rc -eq 2 ] && [ ! -e none.png ] && grep -q 'imbalanced wheel' none.err"

# simulate: the imbalanced model runs; the wheels turn; px py pz are the system momentum
"$NUTATE" simulate rw-dynamic-imbalance --duration 0.1 -o s.csv --quiet
check "simulate: rows and columns" "[ \$(wc -l < s.csv) -gt 5 ] && head -1 s.csv | grep -q 'px,py,pz'"

# orbital stabilisation: the linear response is the only estimate; inertial holding has both
"$NUTATE" info rw-orbital-static --json > o.json
"$NUTATE" info rw-static-imbalance --json > i.json
/usr/bin/python3 - o.json i.json <<'PY' || fail=1
import json, sys
o = json.load(open(sys.argv[1]))["jitter"]
i = json.load(open(sys.argv[2]))
assert o["method"] == "linear_response" and o["target_frame"] == "lvlh" and "linear_response" not in o, o.keys()
assert i["jitter"]["method"] == "closed_form" and i["jitter"]["linear_response"]["method"] == "linear_response"
assert i["spin"]["applies"] is False
for axis in range(3):
    c, l = i["jitter"]["omega_amplitude"][axis], i["jitter"]["linear_response"]["omega_amplitude"][axis]
    assert abs(c - l) <= 1e-6 * c, (c, l)
    # three wheels at one speed: the phasor total is the modulus of their sum, at most the bound
    p = i["jitter"]["omega_phasor"][axis]
    assert 0 < p <= c * (1 + 1e-12), (p, c)
print("ok   info --json: closed form and linear response, phasor total, spin.applies")
PY
"$NUTATE" info rw-orbital-dynamic > od.txt
check "info text, controlled: no torque-free closed forms, the linear response" \
    "! grep -q 'torque-free closed forms)' od.txt && grep -q 'Imbalance jitter (linear response' od.txt && grep -q 'phasor total' od.txt"

# steady start and target_frame refused where they cannot apply: file:line: key: why, exit 2
printf '[initial]\nomega = steady\n[wheel.1]\naxis = 1 0 0\n[wheel.2]\naxis = 0 1 0\n[wheel.3]\naxis = 0 0 1\n[control]\nlaw = lyapunov\n' > st.ini
set +e
"$NUTATE" info st.ini > /dev/null 2> st.err; rc=$?
set -e
check "omega = steady without attitude = target: exit 2" "[ $rc -eq 2 ] && grep -q '^nutate: st.ini:2: initial.omega: ' st.err"
printf 'target_frame = lvlh\n' >> st.ini
sed -i 's/^omega = steady/attitude = target/' st.ini
set +e
"$NUTATE" info st.ini > /dev/null 2> tf.err; rc=$?
set -e
check "target_frame = lvlh without an orbit: exit 2" "[ $rc -eq 2 ] && grep -q '^nutate: st.ini:11: control.target_frame: .*orbit' tf.err"
# a controlled craft started off its steady state over a run shorter than its transient: a warning
"$NUTATE" simulate rw-static-imbalance --set initial.omega='0 0 0' --duration 0.01 -o w.csv --quiet 2> w.err || fail=1
check "transient longer than the run: warned" "grep -q 'transient' w.err"
# camera = orbit on the orbital preset (whose camera_distance = 1 m is the hull views'): the
# Earth fills a good part of the frame and the satellite on it shows its wheels' colour (the
# distance taken literally put the eye inside the Earth: a frame of background only)
"$NUTATE" still rw-orbital-static -t 0.15 --set view.camera=orbit --no-overlay --width 640 --height 360 -o orbit.png --quiet || fail=1
/usr/bin/python3 - orbit.png <<'PY' || fail=1
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB")
px = list(im.getdata())
earth = sum(1 for r, g, b in px if b > 100 and b > r + 40)
wheel = sum(1 for r, g, b in px if r > 150 and r - g > 40 and g - b > 25)
assert earth > 0.10 * len(px), ("the Earth covers", earth / len(px))
assert wheel >= 2, ("wheel-coloured pixels", wheel)
print("ok   camera = orbit with camera_distance = 1 m: the Earth (%.0f %% of the frame), the wheels (%d px)" % (100.0 * earth / len(px), wheel))
PY
exit $fail
