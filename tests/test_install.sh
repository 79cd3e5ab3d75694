#!/usr/bin/env bash
# The install works for a C user: `cmake --install` of this build into a temporary prefix, then
#   1. a CMake project with find_package(nutate) (tests/install_consumer) builds every shipped
#      example examples/api/*.c against nutate::nutate (shared) and nutate::static with the
#      README's one line and nothing more (no -lm: the targets carry what the headers need),
#      and finds the command as nutate::cli;
#   1b. examples/ci (nutate_add_image_test) configures against it and its tests run;
#   2. the same sources built by hand with exactly the README's `cc my.c $(pkg-config --cflags
#      --libs nutate)` (shared), and precession_still with `pkg-config --static` linking
#      libnutate.a;
# each program runs (it checks the simulation against the closed form itself) and renders a
# still, which must decode as a 640x360 PNG that is not blank. The prefix holds no source
# paths: the headers compile from it alone, and the .pc file is relocated by ${pcfiledir}.
set -euo pipefail
: "${NUTATE_SOURCE_DIR:?}" "${NUTATE_BUILD_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
src="$NUTATE_SOURCE_DIR/examples/api/precession_still.c"  # the one --static builds
P="$W/prefix"

cmake --install "$NUTATE_BUILD_DIR" --prefix "$P" > install.log
libdir=$(cd "$P" && find . -name libnutate.so | sed 's|^\./||; s|/libnutate.so$||' | head -1)
[ -n "$libdir" ] || { echo "FAILED: no libnutate.so under $P"; find "$P" -type f; exit 1; }
for f in include/nutate/nutate.h include/nutate/export.h "$libdir/libnutate.a" "$libdir/libnutate.so" \
         "$libdir/pkgconfig/nutate.pc" "$libdir/cmake/nutate/nutateConfig.cmake" \
         "$libdir/cmake/nutate/nutateTargets.cmake" "$libdir/cmake/nutate/NutateImageTest.cmake" \
         bin/nutate share/man/man1/nutate.1 share/bash-completion/completions/nutate share/doc/nutate/LICENSE; do
    if [ -e "$P/$f" ]; then echo "ok   installed $f"; else echo "FAILED: $f not installed"; fail=1; fi
done
soname=$(readelf -d "$P/$libdir/libnutate.so" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
version=$("$P/bin/nutate" --version | awk '{print $2}')
case "$soname" in
    libnutate.so.${version%.*}) echo "ok   SONAME $soname (version $version)";;
    *) echo "FAILED: SONAME '$soname' for version $version"; fail=1;;
esac
if grep -rq "$NUTATE_SOURCE_DIR" "$P/include" "$P/$libdir/pkgconfig" "$P/$libdir/cmake"; then
    echo "FAILED: the install names the source tree:"; grep -rl "$NUTATE_SOURCE_DIR" "$P/include" "$P/$libdir"; fail=1
fi

# The sanitizer build's library needs its runtime in the consumer too.
cflags=()
if grep -q '^NUTATE_SANITIZE:BOOL=ON' "$NUTATE_BUILD_DIR/CMakeCache.txt"; then
    cflags=(-fsanitize=address,undefined)
fi

# check_still NAME PROGRAM...: runs the program (its own check against the closed form) and
# checks the PNG it writes.
check_still() {
    local name=$1; shift
    if ! "$@" "retrograde" "$name.png" > "$name.log" 2>&1; then
        echo "FAILED: $name: $(tail -3 "$name.log")"; fail=1; return
    fi
    if /usr/bin/python3 - "$name.png" <<'PY'
import sys
from PIL import Image
im = Image.open(sys.argv[1]).convert("RGB")
assert im.size == (640, 360), im.size
lo, hi = zip(*im.getextrema())
colours = len(im.getcolors(maxcolors=1 << 20) or [])
# a rendered body, vectors and text: many colours and a wide range, not one flat fill
assert colours > 100 and max(h - l for l, h in zip(lo, hi)) > 128, (colours, lo, hi)
PY
    then echo "ok   $name: ran and wrote a 640x360 picture"; else echo "FAILED: $name: bad PNG"; fail=1; fi
}

# 1. find_package(nutate): every example, each with the README's one line
#    (target_link_libraries(my PRIVATE nutate::nutate), or nutate::static) and nothing added.
cc=$(sed -n 's/^CMAKE_C_COMPILER:[A-Z]*=//p' "$NUTATE_BUILD_DIR/CMakeCache.txt")
examples=("$NUTATE_SOURCE_DIR"/examples/api/*.c)
if cmake -S "$NUTATE_SOURCE_DIR/tests/install_consumer" -B cm -G Ninja -DCMAKE_PREFIX_PATH="$P" \
        -DCMAKE_C_COMPILER="${cc:-cc}" -DCMAKE_C_FLAGS="${cflags[*]:-}" -DCMAKE_BUILD_TYPE=Release \
        -DNT_CONSUMER_SOURCES="$(IFS=';'; echo "${examples[*]}")" > cm.log 2>&1 && cmake --build cm >> cm.log 2>&1; then
    echo "ok   find_package(nutate): ${#examples[@]} examples built against nutate::nutate and nutate::static"
    check_still cmake_shared cm/precession_still_shared
    check_still cmake_static cm/precession_still_static
    for kind in shared static; do
        if cm/cubesat_wheels_$kind > cubesat_$kind.log 2>&1; then echo "ok   cubesat_wheels ($kind) ran"
        else echo "FAILED: cubesat_wheels ($kind): $(tail -3 cubesat_$kind.log)"; fail=1; fi
    done
    if readelf -d cm/precession_still_shared | grep -q 'NEEDED.*libnutate.so'; then echo "ok   nutate::nutate is the shared library"
    else echo "FAILED: precession_still_shared does not need libnutate.so"; fail=1; fi
    if [ "$(cat cm/cli_path.txt)" = "$P/bin/nutate" ] && "$(cat cm/cli_path.txt)" --version > /dev/null; then
        echo "ok   nutate::cli is $P/bin/nutate"
    else echo "FAILED: nutate::cli is '$(cat cm/cli_path.txt)'"; fail=1; fi
else
    echo "FAILED: find_package consumer: $(tail -15 cm.log)"; fail=1
fi

# 1b. the image-test module from the install, in the CI example (examples/ci, a project with no
# language enabled): the first run writes its baselines, the second compares against them.
cp -r "$NUTATE_SOURCE_DIR/examples/ci" ci
if cmake -S ci -B ci/build -DCMAKE_PREFIX_PATH="$P" > ci.log 2>&1 &&
   NUTATE_UPDATE_BASELINES=1 ctest --test-dir ci/build >> ci.log 2>&1 && ctest --test-dir ci/build >> ci.log 2>&1 &&
   [ -s ci/reference/retrograde_t2.png ]; then
    echo "ok   nutate_add_image_test from the install: baselines written, then matched"
else
    echo "FAILED: examples/ci against the install: $(tail -15 ci.log)"; fail=1
fi

# 2. pkg-config: every example with the README's line, `cc my.c $(pkg-config --cflags --libs
#    nutate)`, and nothing added (the sanitizer build's runtime aside).
export PKG_CONFIG_PATH="$P/$libdir/pkgconfig"
for src in "${examples[@]}"; do
    name=$(basename "$src" .c)
    # shellcheck disable=SC2046
    if ${cc:-cc} "${cflags[@]}" "$src" -o "pc_$name" $(pkg-config --cflags --libs nutate) > "pc_$name.log" 2>&1; then
        echo "ok   pkg-config: $name built with the README's line"
    else
        echo "FAILED: cc $name.c \$(pkg-config --cflags --libs nutate): $(tail -5 "pc_$name.log")"; fail=1
    fi
done
if [ -x pc_precession_still ]; then
    check_still pkgconfig_shared env LD_LIBRARY_PATH="$P/$libdir" ./pc_precession_still
    if LD_LIBRARY_PATH="$P/$libdir" ldd ./pc_precession_still | grep "$P/$libdir/libnutate.so" >/dev/null; then echo "ok   pkg-config: linked the installed libnutate.so"
    else echo "FAILED: pc_precession_still does not load $P/$libdir/libnutate.so"; fail=1; fi
fi
if [ -x pc_cubesat_wheels ]; then
    if LD_LIBRARY_PATH="$P/$libdir" ./pc_cubesat_wheels > pc_cubesat.log 2>&1; then echo "ok   pkg-config: cubesat_wheels ran"
    else echo "FAILED: pkg-config cubesat_wheels: $(tail -3 pc_cubesat.log)"; fail=1; fi
fi
if ${cc:-cc} -std=c17 "${cflags[@]}" -static-libgcc -o pc_static "$src" $(pkg-config --cflags nutate) \
        "$P/$libdir/libnutate.a" $(pkg-config --static --libs nutate | sed 's/-lnutate//') > pcs.log 2>&1; then
    echo "ok   pkg-config --static: libnutate.a links with Requires.private/Libs.private"
else
    echo "FAILED: pkg-config --static link: $(tail -5 pcs.log)"; fail=1
fi
exit $fail
