#!/usr/bin/env bash
# nutate info --json: valid UTF-8 JSON whatever bytes a title holds (a Latin-1 byte becomes
# U+FFFD; well-formed UTF-8 passes through), for a scenario and for a composite.
set -u
: "${NUTATE:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
"$NUTATE" info --json direct --set "scenario.title=$(printf 'caf\xe9 \xe2\x82\xac \xe2\x82')" >"$tmp/a.json" || exit 1
python3 - "$tmp/a.json" <<'PY' || fail=1
import json, sys
d = json.loads(open(sys.argv[1], 'rb').read().decode('utf-8', errors='strict'))
want = 'caf\ufffd \u20ac \ufffd\ufffd'
assert d['title'] == want, repr(d['title'])
print('ok   a Latin-1 byte and a truncated sequence become U+FFFD; the euro sign passes')
PY
"$NUTATE" info --json direct-vs-retrograde --set "scenario.title=$(printf '\xff')" >"$tmp/c.json" || exit 1
python3 - "$tmp/c.json" <<'PY' || fail=1
import json, sys
d = json.loads(open(sys.argv[1], 'rb').read().decode('utf-8', errors='strict'))
assert [p['name'] for p in d['panes']] == ['direct', 'retrograde'], d.keys()
assert all(p['title'] == '\ufffd' for p in d['panes'])
print('ok   a composite: each pane\'s JSON valid UTF-8')
PY
exit $fail
