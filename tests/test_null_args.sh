#!/usr/bin/env bash
# Every public function keeps the contract for NULL (docs/design.md, "The library's promises"):
# a NULL handle, input or out-pointer is NT_ERR_INPUT with a message, _destroy(NULL) does
# nothing, err may be NULL. tests/null_args.py takes the functions from include/nutate/*.h (a
# new function is covered without anyone adding it) and writes one call per pointer argument
# with NULL there, and one with NULL in all; tests/null_args_driver.c runs each in a forked
# child, linked against the built libnutate.so. A crash, a hang or NT_OK for a NULL the header
# does not allow fails.
set -euo pipefail
: "${NUTATE_SOURCE_DIR:?}" "${NUTATE_BUILD_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
lib=$(find "$NUTATE_BUILD_DIR" -maxdepth 1 -name 'libnutate.so' | head -1)
[ -n "$lib" ] || { echo "FAILED: no libnutate.so in $NUTATE_BUILD_DIR"; exit 1; }
cflags=()
if grep -q '^NUTATE_SANITIZE:BOOL=ON' "$NUTATE_BUILD_DIR/CMakeCache.txt"; then
    cflags=(-fsanitize=address,undefined)
    # A sanitizer's report must not pass for a call that returned an error (exit 1): it exits
    # 86, which the driver counts as a failure (above 2).
    export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0:handle_segv=0:handle_abort=0:exitcode=86"
    export UBSAN_OPTIONS="${UBSAN_OPTIONS:-}:print_stacktrace=1:halt_on_error=1:exitcode=86"
fi
python3 "$NUTATE_SOURCE_DIR/tests/null_args.py" "$NUTATE_SOURCE_DIR/include/nutate" calls.c
cc -std=c17 -D_POSIX_C_SOURCE=200809L -O0 "${cflags[@]}" -w -I "$NUTATE_SOURCE_DIR/include" calls.c \
    -I "$NUTATE_BUILD_DIR/include" "$NUTATE_SOURCE_DIR/tests/null_args_driver.c" -o null_args -L "$(dirname "$lib")" -lnutate -lm \
    -Wl,-rpath,"$(dirname "$lib")"
./null_args
