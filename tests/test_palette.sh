# nutate palette: every pair of elements shown together stays apart for the common colour-vision
# deficiencies. Under simulated deuteranopia, protanopia and tritanopia (Machado, Oliveira and
# Fernandes 2009, severity 1, applied to linear sRGB) and normal vision, each pair of a group's
# elements differs by CIEDE2000 >= 10 and each element differs from the group's backgrounds by
# >= 20; elements that share a colour on purpose (same_as) have exactly that colour and count
# as one. The CIEDE2000 here is checked against Sharma, Wu and Dalal's (2005) test pairs, and
# the measure against the old dark palette, whose x and y axes it must find too close.
set -eu
: "${NUTATE:?NUTATE must name the nutate binary}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for theme in dark light; do
    "$NUTATE" palette --theme "$theme" --json > "$tmp/$theme.json"
done
"$NUTATE" palette > "$tmp/text.txt"
grep -q '^axis.1 .*#' "$tmp/text.txt"
"$NUTATE" palette --theme sepia 2> "$tmp/err" && { echo "an unknown theme was taken"; exit 1; }
grep -q "dark or light" "$tmp/err"

/usr/bin/python3 - "$tmp/dark.json" "$tmp/light.json" <<'PY'
import json, math, sys
M = {
    "protanopia": [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
    "deuteranopia": [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]],
    "tritanopia": [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]],
    "normal": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
}
def lin(c): return [x / 12.92 if x <= 0.04045 else ((x + 0.055) / 1.055) ** 2.4 for x in c]
def lab(rgb):
    r, g, b = [min(1.0, max(0.0, x)) for x in rgb]
    X = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047
    Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b
    Z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883
    f = lambda t: t ** (1 / 3) if t > (6 / 29) ** 3 else t / (3 * (6 / 29) ** 2) + 4 / 29
    return (116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z)))
def de2000(p, q):
    (L1, a1, b1), (L2, a2, b2) = p, q
    Cb = (math.hypot(a1, b1) + math.hypot(a2, b2)) / 2
    G = 0.5 * (1 - math.sqrt(Cb ** 7 / (Cb ** 7 + 25 ** 7)))
    a1p, a2p = (1 + G) * a1, (1 + G) * a2
    C1, C2 = math.hypot(a1p, b1), math.hypot(a2p, b2)
    h1 = math.degrees(math.atan2(b1, a1p)) % 360 if C1 else 0.0
    h2 = math.degrees(math.atan2(b2, a2p)) % 360 if C2 else 0.0
    dL, dC = L2 - L1, C2 - C1
    dh = 0.0 if C1 * C2 == 0 else (h2 - h1 if abs(h2 - h1) <= 180 else h2 - h1 - 360 if h2 > h1 else h2 - h1 + 360)
    dH = 2 * math.sqrt(C1 * C2) * math.sin(math.radians(dh / 2))
    Lb, Cbp = (L1 + L2) / 2, (C1 + C2) / 2
    if C1 * C2 == 0: hb = h1 + h2
    elif abs(h1 - h2) <= 180: hb = (h1 + h2) / 2
    else: hb = (h1 + h2 + 360) / 2 if h1 + h2 < 360 else (h1 + h2 - 360) / 2
    T = (1 - 0.17 * math.cos(math.radians(hb - 30)) + 0.24 * math.cos(math.radians(2 * hb))
         + 0.32 * math.cos(math.radians(3 * hb + 6)) - 0.20 * math.cos(math.radians(4 * hb - 63)))
    dth = 30 * math.exp(-((hb - 275) / 25) ** 2)
    Rc = 2 * math.sqrt(Cbp ** 7 / (Cbp ** 7 + 25 ** 7))
    SL = 1 + 0.015 * (Lb - 50) ** 2 / math.sqrt(20 + (Lb - 50) ** 2)
    SC, SH = 1 + 0.045 * Cbp, 1 + 0.015 * Cbp * T
    RT = -math.sin(math.radians(2 * dth)) * Rc
    return math.sqrt((dL / SL) ** 2 + (dC / SC) ** 2 + (dH / SH) ** 2 + RT * (dC / SC) * (dH / SH))
# Sharma et al.'s pairs 1, 7, 13, 17, 25 and 34.
for p, q, want in (((50, 2.6772, -79.7751), (50, 0, -82.7485), 2.0425), ((50, 0, 0), (50, -1, 2), 2.3669),
                   ((50, 2.49, -0.001), (50, -2.49, 0.0011), 7.2195), ((50, 2.5, 0), (73, 25, -18), 27.1492),
                   ((60.2574, -34.0099, 36.2677), (60.4626, -34.1751, 39.4387), 1.2644),
                   ((2.0776, 0.0795, -1.135), (0.9033, -0.0636, -0.5514), 0.9082)):
    assert abs(de2000(p, q) - want) < 1e-4, (p, q, de2000(p, q), want)
def seen(rgb, kind):
    l = lin(rgb)
    return lab([sum(M[kind][i][j] * l[j] for j in range(3)) for i in range(3)])
def worst(elements, backgrounds):
    pair, bg = (1e9, None), (1e9, None)
    for kind in M:
        e = [(n, seen(c, kind)) for n, c in elements]
        for i in range(len(e)):
            for n, c in backgrounds:
                pair_bg = de2000(e[i][1], seen(c, kind))
                if pair_bg < bg[0]: bg = (pair_bg, (e[i][0], n, kind))
            for j in range(i + 1, len(e)):
                d = de2000(e[i][1], e[j][1])
                if d < pair[0]: pair = (d, (e[i][0], e[j][0], kind))
    return pair, bg
# The measure fails the old dark palette (h and the y axis 5.2 apart for a protanope).
old = [("h", (1.00, 0.76, 0.18)), ("omega", (0.20, 0.88, 0.95)), ("axis.1", (0.92, 0.26, 0.24)),
       ("axis.2", (0.30, 0.80, 0.32)), ("axis.3", (0.30, 0.52, 1.00)), ("cone.body", (0.45, 0.66, 1.00)),
       ("cone.space", (1.00, 0.60, 0.22)), ("cone.nutation", (0.95, 0.45, 0.85))]
(d, who), _ = worst(old, [])
assert d < 6 and who[:2] == ("h", "axis.2"), ("the old palette should fail", d, who)
for path in sys.argv[1:]:
    doc = json.load(open(path))
    ent = {e["name"]: e for e in doc["entries"]}
    groups = sorted({e["group"] for e in doc["entries"]})
    assert groups == ["plot", "scene"], groups
    for e in doc["entries"]:
        if e["same_as"]:
            assert e["srgb"] == ent[e["same_as"]]["srgb"], ("same_as must be the same colour", e["name"])
    for g in groups:
        el = [(e["name"], e["srgb"]) for e in doc["entries"] if e["group"] == g and e["role"] == "element" and not e["same_as"]]
        bgs = [(e["name"], e["srgb"]) for e in doc["entries"] if e["group"] == g and e["role"] == "background"]
        assert len(el) >= 6 and bgs, (g, el, bgs)
        (dp, wp), (db, wb) = worst(el, bgs)
        print("%s %s: %d distinct elements; closest pair dE00 %.1f %s; closest to a background %.1f %s"
              % (doc["theme"], g, len(el), dp, wp, db, wb))
        assert dp >= 10, (doc["theme"], g, dp, wp)
        assert db >= 20, (doc["theme"], g, db, wb)
PY
echo "test_palette: ok"
