#!/usr/bin/env bash
# The layers of docs/design.md hold (scripts/check-layers: includes point down only, every
# public header names its owner, each header's functions are defined in its owner's folder,
# and src/cli/ stays within its 2 000 lines), and the check can fail: a copy of the tree with
# an upward include, a header without an owner, a function defined in the wrong folder and
# 2 001 more lines in src/cli/ is refused, naming each.
set -euo pipefail
: "${NUTATE_SOURCE_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
check="$NUTATE_SOURCE_DIR/scripts/check-layers"
if "$check" "$NUTATE_SOURCE_DIR" > real.log 2>&1; then
    echo "ok   $(tail -1 real.log)"
else
    echo "FAILED: scripts/check-layers:"; cat real.log; fail=1
fi

mkdir bad
cp -r "$NUTATE_SOURCE_DIR/include" "$NUTATE_SOURCE_DIR/src" bad/
printf '#include "nutate/render.h"\n' >> bad/src/sim/attitude.c              # sim reaching up
printf '#include "nutate/frame.h"\n' >> bad/include/nutate/scene.h           # a header reaching up
printf '#include "cli/cli.h"\n' >> bad/src/study/study.c                      # another module's private header
sed -i 's/Owner: the overlay module/Owner: nobody in particular/' bad/include/nutate/overlay.h
printf 'void nt_scene_destroy(nt_scene *s) { (void)s; }\n' > bad/src/render/stray.c
rm -f bad/src/scene/scene.c
printf '/* padding */\n%.0s' $(seq 2001) > bad/src/cli/padding.c             # src/cli/ over its budget
set +e; "$check" bad > bad.log 2>&1; rc=$?; set -e
nt_check '[ $rc -eq 1 ]' "a tree that breaks the layers is refused (exit $rc)"
for want in "src/sim/attitude.c: sim includes nutate/render.h, which is render's" \
            "include/nutate/scene.h: scene includes nutate/frame.h, which is frame's" \
            "src/study/study.c: includes cli/cli.h, a private header of src/cli/" \
            "include/nutate/overlay.h: owner 'nobody' is not a layer" \
            "include/nutate/scene.h: declares nt_scene_destroy, owned by scene, but src/render/ defines it" \
            "src/cli/: $(( $(cat "$NUTATE_SOURCE_DIR"/src/cli/*.[ch] | wc -l) + 2001 )) lines, over its budget of 2000"; do
    nt_check 'grep -qF "$want" bad.log' "refused: $want"
done
[ $fail -eq 0 ] || cat bad.log
exit $fail
