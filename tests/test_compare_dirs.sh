#!/usr/bin/env bash
# nutate compare on two directories, and the CI formats of any compare:
#   - pairs by relative path, recursively; a missing and an extra file fail, each named; an
#     unreadable pair is exit 3 and named on stderr; hidden names and other extensions are left out;
#   - alternate baselines: NAME_1.png beside NAME.png lets the pair pass when it matches, and the
#     JSON names which one; with none matching the closest is reported;
#   - --jobs 1 and --jobs 4 give the same pairs, metrics and verdicts;
#   - --junit validates against tests/junit.xsd (xmllint), with one testcase per pair, a
#     <failure> holding the metrics and the diff's path, an <error> for the unreadable pair;
#   - --github prints one ::error line per failing pair, escaped;
#   - --report DIR: index.html with every image it names present, failures first; a second run
#     replaces it; a directory that is not a report is refused (exit 2, nothing written);
#   - the single-pair form takes --report, --junit and --baseline too; videos in a directory
#     are compared frame by frame (different frame counts fail);
#   - usage: a file against a directory, --diff with directories: exit 2.
set -euo pipefail
: "${NUTATE:?}" "${NUTATE_SOURCE_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
XSD="$NUTATE_SOURCE_DIR/tests/junit.xsd"

mkdir -p e/sub a/sub e/.hidden a/.hidden
/usr/bin/python3 - <<'PY'
from PIL import Image, ImageDraw
def img(path, shift=0, col=(200, 50, 50), size=(160, 90)):
    im = Image.new("RGB", size, (30, 30, 60)); d = ImageDraw.Draw(im)
    d.ellipse((40 + shift, 20, 100 + shift, 80), fill=col); d.rectangle((5, 5, 30, 12), fill=(255, 255, 255))
    im.save(path)
img("e/same.png"); img("a/same.png")
img("e/sub/moved.png"); img("a/sub/moved.png", shift=3)           # fails: rmse ~ 15
img("e/plat.png"); img("e/plat_1.png", col=(50, 200, 50)); img("a/plat.png", col=(50, 200, 50))
img("e/gone.png"); img("a/new.png")                                 # missing, extra
img("e/size.png"); img("a/size.png", size=(80, 45))                 # mismatch
img("e/broken.png"); open("a/broken.png", "wb").write(b"\x89PNG\r\n\x1a\n" + b"x" * 40)
img("e/.hidden/h.png"); open("e/notes.txt", "w").write("not an image\n")
PY
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=64x48:rate=10:duration=1" -c:v ffv1 -pix_fmt rgb24 e/clip.mkv
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=64x48:rate=10:duration=1" -c:v ffv1 -pix_fmt rgb24 a/clip.mkv

set +e
"$NUTATE" compare e a --max-rmse 1 --json -j 4 --junit j4.xml --report rep --github > run4.out 2> run4.err; rc=$?
"$NUTATE" compare e a --max-rmse 1 --json -j 1 > run1.json 2> run1.err; rc1=$?
set -e
grep -v '^::' run4.out > run4.json
nt_check '[ $rc -eq 3 ] && [ $rc1 -eq 3 ]' "an unreadable pair makes it exit 3 (got $rc, $rc1)"
nt_check 'grep -q "broken.png" run4.err' "the unreadable pair is named on stderr: $(head -1 run4.err)"
/usr/bin/python3 - run4.json run1.json <<'PY' || fail=1
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
st = {p["name"]: p["status"] for p in a["pairs"]}
want = {"same.png": "pass", "sub/moved.png": "fail", "plat.png": "pass", "gone.png": "missing",
        "new.png": "extra", "size.png": "mismatch", "broken.png": "unreadable", "clip.mkv": "pass"}
assert st == want, st
plat = next(p for p in a["pairs"] if p["name"] == "plat.png")
assert plat["baselines"] == 2 and plat["baseline_index"] == 1 and plat["expected"].endswith("plat_1.png"), plat
assert (a["passed"], a["failed"], a["unreadable"], a["jobs"]) == (3, 4, 1, 4), a
strip = lambda s: [{k: v for k, v in p.items() if k != "diff"} for p in s["pairs"]]
assert strip(a) == strip(b), "jobs 1 and jobs 4 differ"
moved = next(p for p in a["pairs"] if p["name"] == "sub/moved.png")
assert moved["rmse"] > 1 and moved["diff"].startswith("rep/img/"), moved
print("ok   pairs by relative path: pass, fail, missing, extra, mismatch, unreadable; alternate chosen; -j 1 == -j 4")
PY

# JUnit: valid, one testcase per pair, the failure has the metrics and the diff's path.
nt_check 'xmllint --noout --schema "$XSD" j4.xml 2> xmllint.err' "JUnit validates against tests/junit.xsd"
nt_check '[ "$(xmllint --xpath "count(//testcase)" j4.xml)" = 8 ]' "JUnit: 8 testcases"
nt_check '[ "$(xmllint --xpath "count(//testcase/failure)" j4.xml)" = 4 ] && [ "$(xmllint --xpath "count(//testcase/error)" j4.xml)" = 1 ]' \
    "JUnit: 4 failures and 1 error"
msg=$(xmllint --xpath 'string(//testcase[@name="sub/moved.png"]/failure/@message)' j4.xml)
nt_check '[[ "$msg" == *"rmse "*"> 1"*"diff: rep/img/"*"-diff.png" ]]' "JUnit failure message: $msg"
nt_check '[ -s "${msg##*diff: }" ]' "the diff the failure names exists"
for bad in 's/tests="8"/tests="eight"/' 's/<failure /<failed /; s/<\/failure>/<\/failed>/'; do
    sed "$bad" j4.xml > broken.xml
    nt_check '! xmllint --noout --schema "$XSD" broken.xml 2> /dev/null' "the schema rejects a JUnit file edited by '$bad'"
done

# GitHub annotations.
nt_check '[ "$(grep -c "^::error file=" run4.out)" = 5 ]' "--github: 5 ::error lines"
nt_check 'grep -q "^::error file=a/sub/moved.png,title=nutate compare sub/moved.png::rmse" run4.out' "--github: file, title and the metric"

# The report: every image it names exists; failures come first.
nt_check '[ -s rep/index.html ] && [ -e rep/.nutate-report ]' "--report wrote rep/index.html"
missing_imgs=$(grep -o 'src="[^"]*"' rep/index.html | sed 's/src="//; s/"$//' | while read -r s; do [ -s "rep/$s" ] || echo "$s"; done)
nt_check '[ -z "$missing_imgs" ] && grep -q "src=\"img/" rep/index.html' "every image of the report is there ${missing_imgs}"
lone=$(python3 - << 'PY'
import re
html = open("rep/index.html").read()
for name, role in (("gone.png", "expected"), ("new.png", "actual")):
    sec = next(s for s in html.split("<section")[1:] if "</span>" + name + "</h2>" in s)
    m = re.search(r'src="(img/[0-9]+-%s\.png)"' % role, sec)
    print("%s:%s" % (name, m.group(1) if m else "none"), end=" ")
PY
)
nt_check '[[ "$lone" != *none* ]] && cmp -s e/gone.png "rep/$(echo "$lone" | sed "s/.*gone.png:\([^ ]*\).*/\1/")"' \
    "the missing pair shows its expected image and the extra one its actual image: $lone"
order=$(grep -o 'data-status="[a-z]*"' rep/index.html | sed 's/.*="//; s/"//' | tr '\n' ' ')
nt_check '[[ "$order" =~ ^((fail|missing|extra|mismatch|unreadable)\ )+(pass\ )+$ ]]' "report order: failures first: $order"
nt_check '! grep -Eiq "(src|href)=\"(https?:)?//" rep/index.html' "the report loads nothing from elsewhere"
nt_check 'grep -q "PSNR per frame" rep/index.html' "the video pair has its per-frame strip"
"$NUTATE" compare e/same.png a/same.png --report rep -q
nt_check '[ "$(grep -c "<section" rep/index.html)" = 1 ] && [ ! -e rep/img/0008-actual.png ]' "a second report replaces the first"
mkdir keep && echo precious > keep/file
set +e; "$NUTATE" compare e a --report keep -q 2> keep.err; rc=$?; set -e
nt_check '[ $rc -eq 2 ] && [ "$(cat keep/file)" = precious ] && [ "$(ls keep)" = file ] && grep -q "not a nutate report" keep.err' \
    "a directory that is not a report is refused, untouched: $(cat keep.err)"
nt_check '[ -z "$(ls -A . | grep "^\.rep\|^\.keep")" ]' "no staging directory is left behind"

# The single-pair form: --report, --junit, --baseline.
set +e
"$NUTATE" compare e/plat.png a/plat.png --junit one.xml -q; rc_a=$?
"$NUTATE" compare e/plat.png a/plat.png --baseline e/plat_1.png --junit one_ok.xml --report one --json > one.json; rc_b=$?
set -e
nt_check '[ $rc_a -eq 1 ] && [ $rc_b -eq 0 ]' "two files: 1 without the alternate, 0 with --baseline (got $rc_a, $rc_b)"
nt_check '[ "$(json_field one.json baseline_index)" = 1 ] && [ -s one/index.html ]' "the single pair names its baseline, has its report"
nt_check 'xmllint --noout --schema "$XSD" one.xml 2>/dev/null && [ "$(xmllint --xpath "count(//failure)" one.xml)" = 1 ]' \
    "two files: the JUnit file has the one failure"

# Videos: different frame counts fail.
rm -rf ve va && mkdir ve va
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=64x48:rate=10:duration=1" -c:v ffv1 -pix_fmt rgb24 ve/v.mkv
ffmpeg -loglevel error -y -f lavfi -i "testsrc2=size=64x48:rate=10:duration=0.5" -c:v ffv1 -pix_fmt rgb24 va/v.mkv
set +e; "$NUTATE" compare ve va --json > v.json 2> v.err; rc=$?; set -e
nt_check '[ $rc -eq 1 ] && grep -q "\"frames_expected\": 10, \"frames_actual\": 5" v.json' "videos of 10 and 5 frames fail (exit $rc)"

# Hostile names and places: a name that is not UTF-8 and one with XML's specials still give valid
# JUnit; a report written inside ACTUAL is not taken for renders on the next run.
rm -rf he ha && mkdir he ha
for n in $'bad\xffname.png' 'a&b<"c">.png'; do cp e/same.png "he/$n"; cp a/sub/moved.png "ha/$n"; done
set +e; "$NUTATE" compare he ha --junit hostile.xml --report ha/rep -q; rc=$?; "$NUTATE" compare he ha --json > again.json; set -e
nt_check '[ $rc -eq 1 ] && xmllint --noout --schema "$XSD" hostile.xml 2> /dev/null' "JUnit of names with invalid UTF-8 and <&\" validates"
nt_check '[ "$(json_field again.json count)" = 2 ]' "a report inside ACTUAL is not paired on the next run"

# Usage.
set +e
"$NUTATE" compare e a/same.png 2> u1.err; u1=$?
"$NUTATE" compare e a --diff d.png 2> u2.err; u2=$?
"$NUTATE" compare e a --jobs 0 2> u3.err; u3=$?
"$NUTATE" compare nowhere a 2> u4.err; u4=$?
set -e
nt_check '[ $u1 -eq 2 ] && grep -q "is a directory but" u1.err' "a directory against a file: exit 2"
nt_check '[ $u2 -eq 2 ] && grep -q "report" u2.err' "--diff with directories: exit 2"
nt_check '[ $u3 -eq 2 ] && grep -q "\-\-jobs" u3.err' "--jobs 0: exit 2"
nt_check '[ $u4 -eq 2 ] && grep -q "nowhere" u4.err' "a missing EXPECTED: exit 2 naming it"
exit $fail
