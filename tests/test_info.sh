# nutate info: the JSON of docs/interface.md's example (inertia 10 10 18, omega 0.3 0 2.0) field by
# field, gravity_gradient present exactly when there is an orbit (a Lagrange body flown rotated
# in LVLH, and the contract's example body flown along LVLH), the text output, usage errors.
set -eu
: "${NUTATE:?NUTATE must name the nutate binary}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/example.ini" <<'EOF'
[scenario]
title = The info --json example of docs/interface.md
duration = 20
[body]
mass = 100
inertia = 10 10 18
[initial]
omega = 0.3 0 2.0
EOF

# The example body held in LVLH on a 7000 km orbit (body axes along LVLH's).
cat > "$tmp/example_orbit.ini" <<'EOF'
[scenario]
duration = 20
[body]
mass = 100
inertia = 10 10 18
[initial]
frame = lvlh
omega = 0 0 0
[orbit]
radius = 7.0e6
mu = 3.986004418e14
gravity_gradient = true
EOF

# Principal moments 10 25 20 in body axes; pitched -90 deg from LVLH, body x (the smallest
# moment) points to nadir: in LVLH I1 = 20, I2 = 25, I3 = 10, k1 = 0.75, k3 = 0.5 (Lagrange).
cat > "$tmp/lagrange.ini" <<'EOF'
[scenario]
duration = 100
[body]
mass = 50
inertia = 10 25 20
[initial]
frame = lvlh
euler_sequence = 123
euler_deg = 0 -90 0
omega = 0 0 0
[orbit]
radius = 7.0e6
mu = 3.986004418e14
gravity_gradient = true
EOF

"$NUTATE" info "$tmp/example.ini" --json > "$tmp/example.json"
"$NUTATE" info "$tmp/example_orbit.ini" --json > "$tmp/example_orbit.json"
"$NUTATE" info "$tmp/lagrange.ini" --json > "$tmp/lagrange.json"
"$NUTATE" info --json > "$tmp/default.json"
# The video a render would make, beside render --plan's (a long run time-scaled, a composite,
# another rate).
for args in "gravity-gradient" "direct-vs-retrograde" "retrograde --fps 24 --duration 7.3"; do
    tag=$(echo "$args" | tr -c 'a-z0-9\n' _)
    "$NUTATE" info --json $args > "$tmp/video_$tag.json"
    "$NUTATE" render --plan $args > "$tmp/plan_$tag.json"
done

python3 - "$tmp" <<'EOF'
import json, math, sys
tmp = sys.argv[1]
def load(name):
    with open(f"{tmp}/{name}") as f:
        text = f.read()
    def reject(token):
        raise AssertionError(f"{name}: {token} is not JSON")
    return json.loads(text, parse_constant=reject)

def near(a, b, tol, what):
    assert abs(a - b) <= tol, f"{what}: {a!r} != {b!r} (tol {tol})"

def mat_near(m, ref, tol, what):
    assert len(m) == 3 and all(len(r) == 3 for r in m), what
    for i in range(3):
        for j in range(3):
            near(m[i][j], ref[i][j], tol, f"{what}[{i}][{j}]")

eye = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
d = load("example.json")
# Exact values to rounding (1e-12): they are sums and products of the inputs.
near(d["mass"], 100.0, 1e-12, "mass")
mat_near(d["inertia"], [[10, 0, 0], [0, 10, 0], [0, 0, 18]], 1e-12, "inertia")
for got, want in zip(d["principal_moments"], [10, 10, 18]):
    near(got, want, 1e-12, "principal_moments")
mat_near(d["principal_axes"], eye, 1e-12, "principal_axes")
s = d["spin"]
for got, want in zip(s["axis"], [0, 0, 1]):
    near(got, want, 1e-12, "spin.axis")
near(s["transverse_inertia"], 10, 1e-12, "transverse_inertia")
near(s["axial_inertia"], 18, 1e-12, "axial_inertia")
near(s["ratio"], 1.8, 1e-12, "ratio")
assert s["precession"] == "retrograde", s["precession"]
# The contract prints these to 2-3 digits: they must round to them.
assert round(s["nutation_deg"], 2) == 4.76, s["nutation_deg"]
assert round(s["omega_angle_deg"], 2) == 8.53, s["omega_angle_deg"]
assert round(s["body_rate"], 1) == 1.6, s["body_rate"]
assert round(s["inertial_rate"], 2) == 3.61, s["inertial_rate"]
# ...and equal the closed forms at full precision.
near(s["nutation_deg"], math.degrees(math.atan2(10 * 0.3, 18 * 2.0)), 1e-12, "nutation_deg")
near(s["omega_angle_deg"], math.degrees(math.atan2(0.3, 2.0)), 1e-12, "omega_angle_deg")
near(s["body_rate"], 0.8 * 2.0, 1e-12, "body_rate")
near(s["inertial_rate"], math.hypot(3.0, 36.0) / 10.0, 1e-12, "inertial_rate")
assert "gravity_gradient" not in d, "no orbit: no gravity_gradient"
assert d["wheel_count"] == 0 and d["wheels"] == []
# An axisymmetric rigid body: the torque-free period is that of omega about the axis, 2 pi / lambda.
near(d["torque_free"]["period"], 2 * math.pi / 1.6, 1e-9, "torque_free.period")

g = load("example_orbit.json")["gravity_gradient"]
for k in ("k1", "k3", "pitch_stable", "roll_yaw_stable", "region", "pitch_period", "orbital_rate"):
    assert k in g, f"gravity_gradient.{k} missing"
near(g["k1"], -0.8, 1e-12, "k1")
near(g["k3"], 0.0, 1e-12, "k3")
assert g["pitch_stable"] is False and g["roll_yaw_stable"] is False and g["region"] == "unstable", g
assert g["pitch_period"] is None, "pitch unstable: no period"
wc = math.sqrt(3.986004418e14 / 7.0e6 ** 3)
near(g["orbital_rate"], wc, 1e-12 * wc, "orbital_rate")

g = load("lagrange.json")["gravity_gradient"]
near(g["k1"], 0.75, 1e-12, "k1")
near(g["k3"], 0.5, 1e-12, "k3")
assert g["pitch_stable"] is True and g["roll_yaw_stable"] is True and g["region"] == "lagrange", g
tp = 2 * math.pi / (wc * math.sqrt(3 * (20 - 10) / 25))
near(g["pitch_period"], tp, 1e-9 * tp, "pitch_period")

dflt = load("default.json")
assert dflt["name"] == "retrograde", dflt["name"]
assert dflt["spin"]["precession"] == "retrograde"
import glob
for path in sorted(glob.glob(f"{tmp}/video_*.json")):
    tag = path[len(tmp) + 7:]
    v, plan = load("video_" + tag), load("plan_" + tag)
    for key, want in (("frames", plan["frames"]), ("fps", plan["fps"]), ("video_duration", plan["duration"]),
                      ("duration", plan["simulated_duration"])):
        assert v[key] == want, f"info --json {tag}: {key} {v[key]!r}, render --plan says {want!r}"
assert load("video_retrograde___fps_24___duration_7_3.json")["frames"] == 175, "7.3 s at 24 fps: 175 frames"
assert "panes" in load("video_direct_vs_retrograde.json")
print("info json ok")
EOF

# Text: readable, with units.
"$NUTATE" info "$tmp/lagrange.ini" > "$tmp/lagrange.txt"
for want in "kg m^2" "principal moments" "lagrange" "pitch libration" "rad/s"; do
    grep -q "$want" "$tmp/lagrange.txt" || { echo "text output lacks '$want'"; cat "$tmp/lagrange.txt"; exit 1; }
done

# --help exits 0; a bad option or scenario exits 2.
"$NUTATE" info --help | grep -q "usage: nutate info"
rc=0; "$NUTATE" info --no-such-option 2>/dev/null || rc=$?
[ "$rc" -eq 2 ] || { echo "bad option: exit $rc, expected 2"; exit 1; }
rc=0; "$NUTATE" info "$tmp/missing.ini" 2>/dev/null || rc=$?
[ "$rc" -eq 2 ] || { echo "missing scenario: exit $rc, expected 2"; exit 1; }
printf '[body]\nmass = 1\ninertia = 1 1 3\n' > "$tmp/impossible.ini"
rc=0; "$NUTATE" info "$tmp/impossible.ini" 2>/dev/null || rc=$?
[ "$rc" -eq 2 ] || { echo "impossible body: exit $rc, expected 2"; exit 1; }
echo "test_info ok"
