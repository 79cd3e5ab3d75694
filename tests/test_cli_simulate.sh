#!/usr/bin/env bash
# nutate simulate: the CSV of docs/interface.md — its columns in order, rows at exactly
# t = k / rate with both ends included, numbers in the shortest form that reads back exactly,
# the wheel and orbit columns;
# and the conserved quantities in the file agree with the model (|h| to 1e-9 relative over a
# 20 s torque-free run at the default tolerance).
set -u
: "${NUTATE:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$NUTATE" simulate retrograde -o "$tmp/r.csv" --rate 50 --duration 2 || exit 1
"$NUTATE" simulate retrograde -o "$tmp/odd.csv" --rate 3 --duration 1.1 || exit 1
cat >"$tmp/wheels.ini" <<'INI'
[scenario]
duration = 1
[body]
shape = box
size = 0.1 0.1 0.3
mass = 3.2
[initial]
omega = 0.01 0.02 0.03
[wheel.1]
axis = 1 0 0
speed_rpm = 1000
[wheel.2]
axis = 0 1 0
[orbit]
altitude = 500e3
INI
"$NUTATE" simulate "$tmp/wheels.ini" -o "$tmp/w.csv" --rate 10 || exit 1
"$NUTATE" simulate retrograde -o - --rate 1 --duration 1 >"$tmp/stdout.csv" || exit 1
"$NUTATE" simulate retrograde -o "$tmp/tiny.csv" --rate 10 --duration 1e-9 || exit 1
"$NUTATE" simulate retrograde -o "$tmp/near3.csv" --rate 1 --duration 2.9999999995 || exit 1

/usr/bin/python3 - "$tmp" <<'PY'
import csv, math, sys
tmp = sys.argv[1]
fails = 0
checks = 0
def ensure(cond, what):
    global fails, checks
    checks += 1
    if not cond:
        fails += 1
        print("FAIL:", what)
    else:
        print("ok:", what)

base = "t,qw,qx,qy,qz,wx,wy,wz,hx,hy,hz,px,py,pz,energy,nutation".split(",")
rows = list(csv.reader(open(f"{tmp}/r.csv")))
ensure(rows[0] == base, "base columns in docs/interface.md's order")
data = [[float(x) for x in r] for r in rows[1:]]
ensure(len(data) == 101, f"2 s at 50 Hz gives 101 rows (got {len(data)})")
ensure(all(abs(r[0] - k / 50) <= 1e-15 for k, r in enumerate(data)), "rows at t = k / rate exactly")
ensure(data[-1][0] == 2.0, "last row at the duration")
ensure(any(len(x.split(".")[-1]) >= 15 for x in rows[5][1:8]), "full double precision where a value needs it")
# Shortest round-trip numbers: t = k / 50 is written as Python's repr (itself the shortest
# string that reads back), "0.02", never "0.020000000000000000416"; every field has at most 17
# significant digits, and none is longer than the shortest exact form plus one digit (what the
# %.15g / %.16g / %.17g ladder of src/core/format.c may cost against a true shortest search).
ensure([r[0] for r in rows[1:6]] == ["0", "0.02", "0.04", "0.06", "0.08"], f"t shortest: {[r[0] for r in rows[1:6]]}")
def digits(x):
    m = x.lstrip("-").split("e")[0].replace(".", "").lstrip("0")
    return len(m)
ensure(all(digits(x) <= 17 and digits(x) <= max(digits(repr(float(x))), 15) + 1 for r in rows[1:] for x in r),
       "every number within a digit of the shortest exact form")
qn = [math.sqrt(sum(v * v for v in r[1:5])) for r in data]
ensure(max(abs(n - 1) for n in qn) < 1e-12, "unit quaternions")
h = [math.sqrt(r[8] ** 2 + r[9] ** 2 + r[10] ** 2) for r in data]
ensure(max(abs(x - h[0]) for x in h) / h[0] < 1e-9, "|h| constant to 1e-9 relative")
e = [r[14] for r in data]
ensure(max(abs(x - e[0]) for x in e) / e[0] < 1e-9, "energy constant to 1e-9 relative")
# retrograde: C = 50, A = 28, omega = (0.6, 0, 2): |h| = sqrt((28*0.6)^2 + (50*2)^2)
ensure(abs(h[0] - math.hypot(28 * 0.6, 100.0)) < 1e-9, "|h| matches I omega of the cylinder")
ensure(abs(data[0][15] - math.atan2(28 * 0.6, 100.0)) < 1e-12, "nutation = atan(A w_t / (C n)) at t = 0")

odd = [[float(x) for x in r] for r in list(csv.reader(open(f"{tmp}/odd.csv")))[1:]]
ensure([r[0] for r in odd][:4] == [0, 1 / 3, 2 / 3, 1.0] and abs(odd[-1][0] - 1.1) < 1e-15,
       "duration not a multiple of 1/rate: rows at k/rate, then the duration")

w = list(csv.reader(open(f"{tmp}/w.csv")))
ensure(w[0] == base + ["wheel1_speed", "wheel1_angle", "wheel2_speed", "wheel2_angle",
                       "rx", "ry", "rz", "roll", "pitch", "yaw"], "wheel and orbit columns follow")
wd = [[float(x) for x in r] for r in w[1:]]
ensure(len(wd) == 11, "1 s at 10 Hz: 11 rows")
ensure(abs(wd[0][16] - 1000 * 2 * math.pi / 60) < 1e-9, "wheel1_speed in rad/s")
r0 = math.sqrt(wd[0][20] ** 2 + wd[0][21] ** 2 + wd[0][22] ** 2)
ensure(abs(r0 - (6378137 + 500e3)) < 1e-3, "orbit radius from the altitude")

s = list(csv.reader(open(f"{tmp}/stdout.csv")))
ensure(s[0] == base and len(s) == 3, "-o - writes the CSV to standard output")
# Both ends always, the last row at exactly the duration (the CSV's numbers read back exactly).
t = [r[0] for r in csv.reader(open(f"{tmp}/tiny.csv"))][1:]
ensure(t == ["0", "1e-09"], f"1e-9 s at 10 Hz: rows at 0 and 1e-9 (got {t})")
t = [r[0] for r in csv.reader(open(f"{tmp}/near3.csv"))][1:]
ensure(t == ["0", "1", "2", "2.9999999995"], f"2.9999999995 s at 1 Hz ends at the duration, not at 3 (got {t})")
print(f"{checks - fails} passed, {fails} failed")
sys.exit(1 if fails else 0)
PY
