#!/usr/bin/env bash
# nutate info --json: always valid UTF-8 JSON. A title must be valid UTF-8 (bad input, exit 2,
# naming the key), well-formed UTF-8 passes through, and a file name, which may hold any bytes,
# has each invalid byte written as U+FFFD — for a scenario and for a composite.
set -u
: "${NUTATE:?}" "${NUTATE_SOURCE_DIR:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
"$NUTATE" info --json direct --set "scenario.title=$(printf 'caf\xe9')" >/dev/null 2>"$tmp/bad.err"
rc=$?
if [ $rc = 2 ] && grep -q "scenario.title: not valid UTF-8" "$tmp/bad.err"; then
    echo "ok   a title that is not UTF-8 is exit 2 naming scenario.title"
else
    echo "FAILED: invalid title: rc $rc: $(cat "$tmp/bad.err")"; fail=1
fi
"$NUTATE" info --json direct --set "scenario.title=$(printf 'caf\xc3\xa9 \xe2\x82\xac')" >"$tmp/a.json" || exit 1
python3 - "$tmp/a.json" <<'PY' || fail=1
import json, sys
d = json.loads(open(sys.argv[1], 'rb').read().decode('utf-8', errors='strict'))
assert d['title'] == 'caf\u00e9 \u20ac', repr(d['title'])
print('ok   well-formed UTF-8 (é, the euro sign) passes through')
PY
bad="$tmp/$(printf 'caf\xe9')"
mkdir -p "$bad"
cp "$NUTATE_SOURCE_DIR/examples/direct.ini" "$bad/x.ini"
"$NUTATE" info --json "$bad/x.ini" >"$tmp/b.json" || exit 1
python3 - "$tmp/b.json" <<'PY' || fail=1
import json, sys
raw = open(sys.argv[1], 'rb').read()
d = json.loads(raw.decode('utf-8', errors='strict'))
assert 'caf\ufffd/x.ini' in d['file'], repr(d['file'])
print('ok   a file name that is not UTF-8: the JSON is valid UTF-8, the byte is U+FFFD')
PY
sed "s|^panes *=.*|panes = $NUTATE_SOURCE_DIR/examples/direct.ini $bad/x.ini|" \
    "$NUTATE_SOURCE_DIR/examples/direct-vs-retrograde.ini" > "$tmp/comp.ini"
"$NUTATE" info --json "$tmp/comp.ini" >"$tmp/c.json" || exit 1
python3 - "$tmp/c.json" <<'PY' || fail=1
import json, sys
d = json.loads(open(sys.argv[1], 'rb').read().decode('utf-8', errors='strict'))
assert len(d['panes']) == 2, d.keys()
print('ok   a composite with such a pane: valid UTF-8 JSON')
PY
exit $fail
