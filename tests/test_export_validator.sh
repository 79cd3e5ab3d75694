#!/usr/bin/env bash
# nutate export: the Khronos glTF-Validator (npm gltf-validator, pinned) reports 0 errors and 0
# warnings for the glb and the gltf of presets of every kind (a top, a composite of two panes,
# imbalanced wheels with magnify, a gravity-gradient libration in LVLH, a flip with the energy
# ellipsoid); nodes carry their names and extras; a composite has one scene per pane; a 20 s
# preset fits in 2 MB. Skipped (77) without node or node_modules (scripts/bootstrap runs npm ci).
set -u
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
command -v node >/dev/null && [ -d "$NUTATE_SOURCE_DIR/node_modules/gltf-validator" ] \
    || { echo "skipped: no node or no node_modules/gltf-validator (npm ci)"; exit 77; }
nt_workdir
fail=0
art="${NUTATE_BUILD_DIR:-.}/artifacts/export"
mkdir -p "$art"
export NUTATE_SOURCE_DIR

nt_run direct "$NUTATE" export direct -o direct.glb
nt_check '[ $rc -eq 0 ]' "export direct -o direct.glb: exit $rc $(cat direct.err)"
"$NUTATE" export direct -o direct.gltf --quiet
"$NUTATE" export direct-vs-retrograde -o composite.glb --quiet
"$NUTATE" export rw-static-imbalance -o wheels.glb --quiet
"$NUTATE" export gravity-gradient -o gg.glb --quiet
"$NUTATE" export dzhanibekov --set view.show_ellipsoid=true -o flip.glb --quiet
node "$NUTATE_SOURCE_DIR/tests/export/validate.mjs" direct.glb direct.gltf composite.glb wheels.glb gg.glb flip.glb \
    > validator.txt 2>&1
vrc=$?
cp validator.txt "$art/validator.txt"
grep -v '^  \[' validator.txt
nt_check '[ $vrc -eq 0 ]' "validator: 0 errors and 0 warnings in every file (exit $vrc)"
nt_check '[ "$(grep -c ": 0 errors, 0 warnings" validator.txt)" -eq 6 ]' "validator: six reports"

# The validator must be able to fail: a glb with a rotation that is not a unit quaternion.
/usr/bin/python3 - direct.glb broken.glb <<'PY'
import json, struct, sys
b = open(sys.argv[1], 'rb').read()
n = struct.unpack('<I', b[12:16])[0]
j = json.loads(b[20:20 + n])
for node in j['nodes']:
    if 'rotation' in node:
        node['rotation'] = [0.6, 0, 0, 0.6]
        break
t = json.dumps(j).encode()
t += b' ' * (-len(t) % 4)
rest = b[20 + n:]
out = b[:8] + struct.pack('<I', 20 + len(t) + len(rest)) + struct.pack('<I', len(t)) + b[16:20] + t + rest
open(sys.argv[2], 'wb').write(out)
PY
node "$NUTATE_SOURCE_DIR/tests/export/validate.mjs" broken.glb > broken.txt 2>&1
brc=$?
nt_check '[ $brc -ne 0 ] && grep -q ROTATION_NON_UNIT broken.txt' "validator: a non-unit rotation is reported ($(head -1 broken.txt))"

"$NUTATE" simulate direct --rate 960 -o dense.csv --quiet
/usr/bin/python3 - <<'PY' || fail=1
import json, os, struct
def load(path):
    b = open(path, 'rb').read()
    n = struct.unpack('<I', b[12:16])[0]
    return json.loads(b[20:20 + n])
bad = 0
def check(cond, what):
    global bad
    print(('ok   ' if cond else 'FAILED: ') + what)
    bad |= not cond
d = load('direct.glb')
names = [n['name'] for n in d['nodes']]
for want in ('pane', 'camera', 'hull', 'hull.shape', 'h', 'omega', 'axis.x', 'axis.y', 'axis.z', 'cone.body',
             'cone.space', 'cone.nutation', 'trace.omega', 'trace.spin', 'grid'):
    check(want in names, f'direct.glb: a node named {want}')
hull = names.index('hull')
body = [names[c] for c in d['nodes'][hull]['children']]
check({'hull.shape', 'cone.body', 'axis.x'} <= set(body), f'direct.glb: hull.shape, cone.body, axis.x ride the hull ({body})')
check('cone.space' not in body, 'direct.glb: the space cone is fixed (not under hull)')
ex = d['scenes'][0]['extras']
check(ex['title'].startswith('Direct precession') and abs(ex['ratio_C_over_A'] - 0.2143) < 1e-3,
      f"direct.glb: scene extras carry the title and C/A ({ex['title']}, {ex['ratio_C_over_A']:.4f})")
anim = d['animations'][0]
targets = {(names[c['target']['node']], c['target']['path']) for c in anim['channels']}
check(('hull', 'rotation') in targets and ('omega', 'rotation') in targets, 'direct.glb: hull and omega rotations animated')
check(len(d['animations']) == 1, 'direct.glb: one animation')
c = load('composite.glb')
check(len(c['scenes']) == 2 and [s['name'] for s in c['scenes']] == ['pane.1', 'pane.2'],
      f"composite.glb: one scene per pane ({[s['name'] for s in c['scenes']]})")
roots = [c['nodes'][i]['name'] for s in c['scenes'] for i in s['nodes']]
check(roots == ['pane.1', 'pane.2'], f'composite.glb: roots {roots}')
w = load('wheels.glb')
wn = [n['name'] for n in w['nodes']]
check(all(f'wheel.{k}' in wn and f'wheel.{k}.static' in wn for k in (1, 2, 3)), 'wheels.glb: wheel.1..3 and their static marks')
wt = {(wn[c['target']['node']], c['target']['path']) for c in w['animations'][0]['channels']}
check(('wheel.1', 'rotation') in wt, 'wheels.glb: wheel.1 spins (rotation animated)')
check(w['scenes'][0]['extras']['magnify'] == 100000, 'wheels.glb: extras carry magnify')
f = load('flip.glb')
check('ellipsoid' in [n['name'] for n in f['nodes']], 'flip.glb: the energy ellipsoid')
# The hull's keyframes against the run itself at 8x the samples they were chosen from
# (`simulate --rate 960`): glTF's slerp between them within 1e-4 rad.
import csv, math
b = open('direct.glb', 'rb').read()
n = struct.unpack('<I', b[12:16])[0]
bin0 = 20 + n + 8
def floats(acc):
    a = d['accessors'][acc]
    v = d['bufferViews'][a['bufferView']]
    w = {'SCALAR': 1, 'VEC3': 3, 'VEC4': 4}[a['type']]
    off = bin0 + v.get('byteOffset', 0) + a.get('byteOffset', 0)
    flat = struct.unpack(f"<{a['count'] * w}f", b[off:off + 4 * a['count'] * w])
    return [flat[i * w:(i + 1) * w] for i in range(a['count'])]
ch = next(c for c in anim['channels'] if names[c['target']['node']] == 'hull' and c['target']['path'] == 'rotation')
smp = anim['samplers'][ch['sampler']]
kt, kq = [x[0] for x in floats(smp['input'])], floats(smp['output'])
def slerp(a, c, f):
    dot = sum(x * y for x, y in zip(a, c))
    s = -1.0 if dot < 0 else 1.0
    dot = min(1.0, abs(dot))
    th = math.acos(dot)
    if th < 1e-9:
        r = [x + f * (s * y - x) for x, y in zip(a, c)]
    else:
        r = [(math.sin((1 - f) * th) * x + s * math.sin(f * th) * y) / math.sin(th) for x, y in zip(a, c)]
    nr = math.sqrt(sum(x * x for x in r))
    return [x / nr for x in r]
def angle(a, c):  # x y z w each
    w = a[3] * c[3] + a[0] * c[0] + a[1] * c[1] + a[2] * c[2]
    x = a[3] * c[0] - a[0] * c[3] - (a[1] * c[2] - a[2] * c[1])
    y = a[3] * c[1] - a[1] * c[3] - (a[2] * c[0] - a[0] * c[2])
    z = a[3] * c[2] - a[2] * c[3] - (a[0] * c[1] - a[1] * c[0])
    return 2 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w))
worst, k, rows = 0.0, 0, 0
for r in csv.DictReader(open('dense.csv')):
    t = float(r['t'])
    while k + 2 < len(kt) and kt[k + 1] <= t:
        k += 1
    f = min(1.0, max(0.0, (t - kt[k]) / (kt[k + 1] - kt[k])))
    q = slerp(kq[k], kq[k + 1], f)
    worst = max(worst, angle(q, [float(r['qx']), float(r['qy']), float(r['qz']), float(r['qw'])]))
    rows += 1
check(worst <= 1e-4, f'direct.glb: hull keys ({len(kt)}) within {worst:.3g} rad of the run at {rows} times (960 Hz; <= 1e-4)')
size = os.path.getsize('direct.glb')
check(size <= 2 * 1024 * 1024, f'direct.glb (20 s): {size} bytes <= 2 MB')
exit(bad)
PY
ls -l ./*.glb ./*.gltf | awk '{print "size " $5 " " $9}'
exit $fail
