#!/usr/bin/env bash
# The public headers keep one convention (scripts/check-headers: NT_API on every declaration,
# extern "C" in every header, the umbrella includes them all) and stand alone: each compiles
# by itself from include/ only (no src/ path, no OSMesa/FFmpeg/Cairo/GSL header), as C17 with
# the project's warnings, and the umbrella header compiles as C++ too; and libnutate.so exports
# exactly the declared functions and objects (-fvisibility=hidden with NT_API).
set -euo pipefail
: "${NUTATE_SOURCE_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
if "$NUTATE_SOURCE_DIR/scripts/check-headers" "$NUTATE_SOURCE_DIR/include/nutate" > check.log 2>&1; then
    echo "ok   scripts/check-headers"
else
    echo "FAILED: scripts/check-headers:"; cat check.log; fail=1
fi
# include/nutate/version.h is generated at configure time, into the build's include/.
generated=()
[ -n "${NUTATE_BUILD_DIR:-}" ] && generated=(-I "$NUTATE_BUILD_DIR/include")
n=0
for h in "$NUTATE_SOURCE_DIR"/include/nutate/*.h ${NUTATE_BUILD_DIR:+"$NUTATE_BUILD_DIR"/include/nutate/*.h}; do
    name=nutate/$(basename "$h")
    printf '#include "%s"\n#include "%s"\ntypedef int nt_one_tu;\n' "$name" "$name" > one.c
    if cc -std=c17 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes -Werror -fsyntax-only \
          -I "$NUTATE_SOURCE_DIR/include" "${generated[@]}" one.c 2> one.err; then
        n=$((n + 1))
    else
        echo "FAILED: $name does not compile alone:"; head -5 one.err; fail=1
    fi
done
echo "ok   $n headers compile alone, twice included"
# Only the C library's headers and our own: a user needs no other package's headers.
others=$(grep -hE '^#\s*include' "$NUTATE_SOURCE_DIR"/include/nutate/*.h | grep -vE '"nutate/[a-z0-9_]+\.h"|<(math|stdarg|stdbool|stddef|stdint|stdio)\.h>' || true)
if [ -n "$others" ]; then echo "FAILED: public headers include $others"; fail=1; else echo "ok   only standard and nutate/ includes"; fi
if command -v c++ > /dev/null; then
    printf '#include "nutate/nutate.h"\nint main() { nt_error e = {}; return (int)e.code; }\n' > umbrella.cpp
    if c++ -std=c++17 -Wall -Werror -I "$NUTATE_SOURCE_DIR/include" "${generated[@]}" -fsyntax-only umbrella.cpp 2> cxx.err; then
        echo "ok   nutate/nutate.h compiles as C++17"
    else
        echo "FAILED: nutate/nutate.h as C++:"; head -10 cxx.err; fail=1
    fi
fi
# The shared library exports exactly what the headers declare: nothing internal, nothing missing.
so="${NUTATE_BUILD_DIR:-}/libnutate.so"
if [ -e "$so" ]; then
    { "$NUTATE_SOURCE_DIR/scripts/check-headers" --names "$NUTATE_SOURCE_DIR/include/nutate"
      "$NUTATE_SOURCE_DIR/scripts/check-headers" --names "$NUTATE_BUILD_DIR/include/nutate"; } | sort -u > declared.txt
    # (sanitizer builds add their own __odr_asan.* symbols: not ours)
    nm -D --defined-only "$so" | awk '$3 !~ /^__/ { print $3 }' | sort -u > exported.txt
    extra=$(comm -13 declared.txt exported.txt | tr '\n' ' ')
    missing=$(comm -23 declared.txt exported.txt | tr '\n' ' ')
    if [ -z "$extra$missing" ]; then echo "ok   libnutate.so exports the $(wc -l < exported.txt) declared symbols and nothing else"
    else echo "FAILED: exported but not declared: $extra; declared but not exported: $missing"; fail=1; fi
fi
exit $fail
