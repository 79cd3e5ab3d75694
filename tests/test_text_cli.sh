#!/usr/bin/env bash
# Titles, captions and annotations are Pango markup (docs/scenario.md): markup changes the frame
# (a subscript is not the same pixels as the plain letters), a title that is plain text with "<"
# or "&" is drawn as written without a word, one that looks meant as markup but is not valid
# gets one warning naming file:line: key and is drawn as written, and broken UTF-8 in a title
# is refused with file:line: key: why, exit 2.
set -eu
: "${NUTATE:?}" "${NUTATE_SOURCE_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
fail=0
nt_workdir
py=/usr/bin/python3

# scenario FILE TITLE [CAPTION]: an oblate cylinder's precession under TITLE (and a caption at 0 s).
scenario() {
    printf '[scenario]\ntitle = %s\nduration = 4\n\n[body]\nshape = cylinder\nradius = 1.0\nlength = 0.6\nmass = 100\n\n[initial]\nomega = 0.6 0 2.0\n' "$2" > "$1"
    if [ $# -ge 3 ]; then printf '\n[caption.1]\nt = 0\nduration = 3\ntext = %s\n' "$3" >> "$1"; fi
}
still() { "$NUTATE" still "$1" -t 1 --width 640 --height 360 --quiet -o "$2"; }

# Markup is drawn as markup: omega with a subscript z is not "ωz", and the caption's too.
scenario sub.ini 'ω<sub>z</sub> and I<sub>1</sub> &gt; I<sub>2</sub>' 'caption ω<sub>z</sub>'
scenario flat.ini 'ωz and I1 > I2' 'caption ωz'
nt_run sub still sub.ini sub.png
nt_check '[ $rc -eq 0 ] && [ ! -s sub.err ]' "valid markup: no warning (exit $rc: $(cat sub.err))"
still flat.ini flat.png
$py - <<'PY' || fail=1
from PIL import Image
a = Image.open("sub.png").convert("L"); b = Image.open("flat.png").convert("L")
W, H = a.size
def rows_differ(y0, y1):
    return sum(1 for y in range(y0, y1) for x in range(0, W, 1) if abs(a.getpixel((x, y)) - b.getpixel((x, y))) > 40)
title = rows_differ(0, 40)
caption = rows_differ(200, 330)
ok = title > 20 and caption > 20
print(("ok   " if ok else "FAILED: ") + "subscripts change the title (%d px) and the caption (%d px)" % (title, caption))
raise SystemExit(0 if ok else 1)
PY

# Plain text with < or & (files written before titles took markup): drawn as written, silent,
# the same pixels as the escaped markup of the same words.
scenario lt.ini 'Prolate: C < A & stable'
scenario lt_escaped.ini 'Prolate: C &lt; A &amp; stable'
nt_run lt still lt.ini lt.png
nt_check '[ $rc -eq 0 ] && [ ! -s lt.err ]' "plain title with < and &: no warning (exit $rc: $(cat lt.err))"
still lt_escaped.ini lt_escaped.png
nt_check 'cmp -s lt.png lt_escaped.png' "plain \"C < A & stable\" looks as its escaped markup"

# Meant as markup but broken: one warning naming the line and the key, drawn as written.
scenario broken.ini 'ω<sub>z and <i>more' 'x<b>y'
nt_run broken still broken.ini broken.png
title_line=$(grep -n '^title' broken.ini | cut -d: -f1)
text_line=$(grep -n '^text' broken.ini | cut -d: -f1)
nt_check '[ $rc -eq 0 ] && [ -s broken.png ]' "broken markup is no error (exit $rc)"
nt_check 'grep -q "broken.ini:$title_line: scenario.title: not valid markup (the text ends with element .i. still open): drawn as written" broken.err' \
    "warning names broken.ini:$title_line: scenario.title ($(head -1 broken.err))"
nt_check 'grep -q "broken.ini:$text_line: caption.1.text: not valid markup" broken.err' "and the caption's line $text_line"
nt_check '[ "$(grep -c "not valid markup" broken.err)" -eq 2 ]' "one warning each ($(grep -c "not valid markup" broken.err))"
scenario literal.ini 'ω&lt;sub&gt;z and &lt;i&gt;more' 'x&lt;b&gt;y'
still literal.ini literal.png
nt_check 'cmp -s broken.png literal.png' "broken markup is drawn as written (as its escaped form)"
nt_run set "$NUTATE" info retrograde --set 'scenario.title=a<b>c'
nt_check 'grep -q "scenario.title: not valid markup" set.err' "--set is checked too ($(cat set.err))"

# Broken UTF-8 in a title: refused with its line, exit 2, no crash, nothing written.
scenario bad.ini "$(printf 'Oblate \xce body')"
bad_line=$(grep -an '^title' bad.ini | cut -d: -f1)
set +e; "$NUTATE" still bad.ini -o bad.png --quiet 2> bad.err; rc=$?; set -e
nt_check '[ $rc -eq 2 ] && [ ! -e bad.png ]' "broken UTF-8 title: exit $rc, no file"
nt_check 'grep -q "bad.ini:$bad_line: scenario.title: not valid UTF-8" bad.err' "message: $(cat bad.err)"
scenario badcap.ini 'ok' "$(printf 'x \xff y')"
set +e; "$NUTATE" info badcap.ini > /dev/null 2> badcap.err; rc=$?; set -e
nt_check '[ $rc -eq 2 ] && grep -q "badcap.ini:[0-9]*: caption.1.text: not valid UTF-8" badcap.err' \
    "broken UTF-8 caption: exit $rc: $(cat badcap.err)"

# Right to left in a title: drawn (not refused, not boxes of missing glyphs).
scenario rtl.ini 'עברית والعربية'
nt_run rtl still rtl.ini rtl.png
nt_check '[ $rc -eq 0 ] && [ ! -s rtl.err ]' "a Hebrew and Arabic title renders (exit $rc)"
exit $fail
