#!/usr/bin/env bash
# nutate — src/core/shortest_tables.h is what scripts/gen_shortest_tables.py writes, byte for
# byte (the powers of five the number writer multiplies by come from exact integers).
set -euo pipefail
src="${NUTATE_SOURCE_DIR:?}"
tmp="$(mktemp)"
trap 'rm -f "$tmp"' EXIT
python3 "$src/scripts/gen_shortest_tables.py" > "$tmp"
if ! cmp -s "$tmp" "$src/src/core/shortest_tables.h"; then
  echo "src/core/shortest_tables.h differs from scripts/gen_shortest_tables.py's output:" >&2
  diff "$tmp" "$src/src/core/shortest_tables.h" | head -20 >&2
  exit 1
fi
echo "ok   shortest_tables.h matches its generator"
