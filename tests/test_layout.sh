# The lecture figure's layout, checked through `still --layout-json` for every preset at three
# instants (a tenth, a half and nine tenths of its run) and three sizes (1280x720, 960x540,
# 640x360): every label drawn lies inside the frame and below the header band, no label
# overlaps another, none is crossed by an arrow's shaft (origin to tip, as drawn), and none is
# set in under 9 px; the overlay's blocks (header, legend, parameter box, wheels' speeds) lie
# inside the frame, apart from each other and from the labels, none set in under 9 px; h and ω
# (fitted over the whole run) lie in the view below the header, and every trace in the view.
set -eu
: "${NUTATE:?NUTATE must name the nutate binary}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$NUTATE" presets | awk '{print $1}' > "$tmp/presets"
/usr/bin/python3 - "$NUTATE" "$tmp" <<'PY'
import json, subprocess, sys
exe, tmp = sys.argv[1], sys.argv[2]
presets = open(tmp + "/presets").read().split()
def meet(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]
def crosses(box, seg):
    # does the segment pass through the box (Liang-Barsky clip)?
    x0, y0, x1, y1 = seg
    dx, dy = x1 - x0, y1 - y0
    t0, t1 = 0.0, 1.0
    for p, q in ((-dx, x0 - box[0]), (dx, box[2] - x0), (-dy, y0 - box[1]), (dy, box[3] - y0)):
        if p == 0:
            if q < 0: return False
            continue
        r = q / p
        if p < 0: t0 = max(t0, r)
        else: t1 = min(t1, r)
        if t0 > t1: return False
    return True
fails, frames, crossings, checked = [], 0, 0, 0
for p in presets:
    info = json.loads(subprocess.run([exe, "info", p, "--json"], capture_output=True, check=True).stdout)
    panes = info.get("panes", [info])
    dur = min(float(x.get("duration", x.get("physics", {}).get("duration", 0)) or 0) for x in panes) if panes else 0
    if not dur > 0:
        dur = float(info.get("duration", 1.0))
    for f in (0.1, 0.5, 0.9):
        for w, h in ((1280, 720), (960, 540), (640, 360)):
            out = "%s/%s_%d_%g.json" % (tmp, p, w, f)
            subprocess.run([exe, "still", p, "-t", "%.6g" % (f * dur), "--width", str(w), "--height", str(h),
                            "--msaa", "1", "-o", tmp + "/x.png", "--layout-json", out, "--quiet"], check=True)
            doc = json.load(open(out))
            frames += 1
            where = "%s t=%.3g %dx%d" % (p, f * dur, w, h)
            for pane in doc["panes"]:
                labels = pane["labels"]
                v = pane["view"]
                head = pane["header"][3] if "header" in pane else v[1]
                # h and omega, fitted over the whole run, stay in the view and out of the header
                for a in pane["arrows"]:
                    if a["name"] not in ("h", "omega"):
                        continue
                    x0, y0, x1, y1 = a["segment"]
                    for x, y in ((x0, y0), (x1, y1)):
                        if x < v[0] - 0.5 or x > v[2] + 0.5 or y < head - 0.5 or y > v[3] + 0.5:
                            fails.append("%s: arrow %s reaches (%.1f, %.1f), outside the view %s below the header (%.1f)"
                                         % (where, a["name"], x, y, v, head))
                # the traces stay in the view (a scenario's own camera_distance may bring the
                # spin axis's tip up to the header: rw-dynamic-imbalance's, by 7 px at 720 px)
                for tr in pane.get("traces", []):
                    b = tr["box"]
                    if b[0] < v[0] - 0.5 or b[2] > v[2] + 0.5 or b[1] < v[1] - 0.5 or b[3] > v[3] + 0.5:
                        fails.append("%s: a trace reaches %s, outside the view %s"
                                     % (where, [round(c, 1) for c in b], v))
                items = pane.get("overlay", [])
                for i, it in enumerate(items):
                    b = it["box"]
                    if b[0] < -0.5 or b[1] < -0.5 or b[2] > w + 0.5 or b[3] > h + 0.5:
                        fails.append("%s: %s outside the frame %s" % (where, it["name"], b))
                    if it["size"] < 9.0:
                        fails.append("%s: %s set in %.2f px (under 9)" % (where, it["name"], it["size"]))
                    for o in items[i + 1:]:
                        if meet(b, o["box"]):
                            fails.append("%s: %s and %s overlap" % (where, it["name"], o["name"]))
                    for l in labels:
                        if it["name"] != "header" and meet(b, l["box"]):
                            fails.append("%s: label %r over the %s" % (where, l["text"], it["name"]))
                top = pane["header"][3] if "header" in pane else pane["view"][1]
                for i, l in enumerate(labels):
                    b = l["box"]
                    checked += 1
                    if b[0] < 0 or b[1] < 0 or b[2] > w or b[3] > h:
                        fails.append("%s: label %r outside the frame %s" % (where, l["text"], b))
                    if b[1] < top - 0.5:
                        fails.append("%s: label %r in the header band (top %.1f, header to %.1f)" % (where, l["text"], b[1], top))
                    for m in labels[i + 1:]:
                        if meet(b, m["box"]):
                            fails.append("%s: labels %r and %r overlap" % (where, l["text"], m["text"]))
                    if l.get("size", 0) < 9.0:
                        fails.append("%s: label %r set in %.2f px (under 9)" % (where, l["text"], l.get("size", 0)))
                    for a in pane["arrows"]:
                        if crosses(b, a["segment"]):
                            crossings += 1
                            fails.append("%s: arrow %r crosses label %r" % (where, a["name"], l["text"]))
print("%d frames, %d labels; %d label/arrow crossings" % (frames, checked, crossings))
for x in fails[:40]:
    print("FAILED:", x)
sys.exit(1 if fails else 0)
PY
echo "test_layout: ok"
