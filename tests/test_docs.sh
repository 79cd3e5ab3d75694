#!/usr/bin/env bash
# The documentation a comment points to is in the repository: every `docs/NAME.md` cited in the
# sources, headers, tests, benchmarks, scripts and docs exists, and nothing cites a document
# that is not part of the repository (the team's INTERFACE/PHYSICS/DESIGN notes are restated in
# docs/interface.md, docs/physics.md and docs/design.md). The manual page renders without
# warnings where man is installed.
set -uo pipefail
: "${NUTATE_SOURCE_DIR:?}"
cd "$NUTATE_SOURCE_DIR" || exit 1
fail=0
dirs=(src include tests bench docs scripts cmake examples README.md CMakeLists.txt)
outside=$(grep -rnE '\b(INTERFACE|PHYSICS|DESIGN)\.md' "${dirs[@]}" --exclude=test_docs.sh || true)
if [ -n "$outside" ]; then echo "FAILED: citations of documents outside the repository:"; echo "$outside"; fail=1
else echo "ok   no citation of a document outside the repository"; fi
n=0
for doc in $(grep -rhoE 'docs/[a-z0-9_-]+\.(md|1)' "${dirs[@]}" | sort -u); do
    n=$((n + 1))
    [ -f "$doc" ] || { echo "FAILED: $doc is cited but does not exist"; fail=1; }
done
echo "ok   $n cited docs/ files checked"
# Links between the docs (relative, as GitHub resolves them).
for md in docs/*.md README.md; do
    for link in $(grep -oE '\]\([^)#:]+\)' "$md" | sed 's/^](//; s/)$//'); do
        [ -e "$(dirname "$md")/$link" ] || { echo "FAILED: $md links to $link, which does not exist"; fail=1; }
    done
done
echo "ok   relative links resolve"
if command -v man > /dev/null; then
    warn=$(MANWIDTH=80 man --warnings -l docs/nutate.1 2>&1 > /dev/null)
    if [ -n "$warn" ]; then echo "FAILED: docs/nutate.1: $warn"; fail=1; else echo "ok   docs/nutate.1 renders without warnings"; fi
fi
exit $fail
