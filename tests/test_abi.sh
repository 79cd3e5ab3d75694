#!/usr/bin/env bash
# The ABI holds: every symbol of the committed baseline (abi/libnutate.abi: name, function or
# object size, the declaration's types) is still exported by libnutate.so, unchanged, unless
# the SONAME changed (scripts/abi-baseline). Additions pass. The check can fail: a baseline
# with a symbol the library lacks, and one with a changed signature, are refused under the
# same SONAME and accepted under another.
set -euo pipefail
: "${NUTATE_SOURCE_DIR:?}" "${NUTATE_BUILD_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
abi="$NUTATE_SOURCE_DIR/scripts/abi-baseline"
if "$abi" check "$NUTATE_BUILD_DIR" > check.log 2>&1; then echo "ok   $(tail -1 check.log)"
else echo "FAILED: scripts/abi-baseline check:"; grep -v '^added' check.log; fail=1; fi

# A copy of the tool and its baseline, doctored.
mkdir -p t/scripts t/abi t/include
cp "$NUTATE_SOURCE_DIR/scripts/abi-baseline" "$NUTATE_SOURCE_DIR/scripts/check-headers" t/scripts/
cp -r "$NUTATE_SOURCE_DIR/include/nutate" t/include/
base="$NUTATE_SOURCE_DIR/abi/libnutate.abi"
{ cat "$base"; echo "nt_no_such_function function void nt_no_such_function(void)"; } > t/abi/libnutate.abi
set +e; t/scripts/abi-baseline check "$NUTATE_BUILD_DIR" > gone.log 2>&1; rc=$?; set -e
nt_check '[ $rc -eq 1 ] && grep -q "REMOVED  nt_no_such_function" gone.log' "a symbol gone under the same SONAME is refused (exit $rc)"
sed 's/^nt_sim_advance function .*/nt_sim_advance function nt_result nt_sim_advance(nt_sim *, float, nt_sample *, nt_error *)/' \
    "$base" > t/abi/libnutate.abi
set +e; t/scripts/abi-baseline check "$NUTATE_BUILD_DIR" > changed.log 2>&1; rc=$?; set -e
nt_check '[ $rc -eq 1 ] && grep -q "CHANGED  nt_sim_advance" changed.log' "a changed signature under the same SONAME is refused (exit $rc)"
sed -e 's/^SONAME .*/SONAME libnutate.so.0.0/' -e '/^nt_version /d' t/abi/libnutate.abi > t/abi/x && mv t/abi/x t/abi/libnutate.abi
set +e; t/scripts/abi-baseline check "$NUTATE_BUILD_DIR" > bumped.log 2>&1; rc=$?; set -e
nt_check '[ $rc -eq 0 ] && grep -q "added    nt_version" bumped.log' "the same change with a new SONAME passes, an addition is listed (exit $rc)"
exit $fail
