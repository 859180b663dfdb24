#!/bin/sh
# test_install: `cmake --install` into a fresh prefix has every file
# docs/library.md ("Install") lists; the tree, moved elsewhere, runs
# (bin/skinforge finds its library through $ORIGIN, the library finds its
# three.js beside it) and is built against: examples/ through find_package
# and through pkg-config (test_examples runs what this builds), and a
# program linking libskinforge.a statically.
# Usage: test_install.sh BUILD SOURCE VERSION CC CXX CFLAGS LDFLAGS
set -u
build=$1 source=$2 version=$3 cc=$4 cxx=$5 cflags=$6 ldflags=$7
work=$build/tests/install
failed=0
fail() { echo "FAIL: $*"; failed=1; }
run() { # a step's output is shown only when it fails
    log=$work/step.log
    "$@" >"$log" 2>&1 || { fail "$*"; tail -n 30 "$log"; return 1; }
}

rm -rf "$work" "$build/tests/examples-cmake" "$build/tests/examples-pkgconfig"
mkdir -p "$work"
run cmake --install "$build" --prefix "$work/prefix" || exit 1

# What is installed where.
p=$work/prefix
for file in bin/skinforge lib/libskinforge.so lib/libskinforge.so.${version%.*} \
            lib/libskinforge.so.$version lib/libskinforge.a include/skinforge.h \
            include/skinforge/sf_api.h include/skinforge/sf_session.h \
            share/skinforge/presets/human.json share/skinforge/presets/blended.json \
            share/skinforge/presets/images/scales.png share/skinforge/colour/skinforge.ocio \
            share/doc/skinforge/library.md share/man/man1/skinforge.1 \
            lib/cmake/skinforge/skinforgeConfig.cmake \
            lib/cmake/skinforge/skinforgeConfigVersion.cmake \
            lib/cmake/skinforge/skinforgeTargets.cmake lib/pkgconfig/skinforge.pc; do
    [ -s "$p/$file" ] || fail "not installed: $file"
done
for header in "$source"/include/skinforge/*.h; do
    [ -f "$p/include/skinforge/${header##*/}" ] || fail "not installed: include/skinforge/${header##*/}"
done
[ "$(readlink "$p/lib/libskinforge.so")" = "libskinforge.so.${version%.*}" ] ||
    fail "lib/libskinforge.so does not link to the SONAME libskinforge.so.${version%.*}"
grep -q '^\.TH SKINFORGE "1"' "$p/share/man/man1/skinforge.1" || fail "skinforge.1 has no .TH line"
for section in 'SKINFORGE RENDER' 'SKINFORGE EXPORT' 'SKINFORGE INFO'; do
    grep -q "^\.SH \"*$section" "$p/share/man/man1/skinforge.1" || fail "skinforge.1 lacks $section"
done
if command -v man >/dev/null 2>&1; then
    page=$(MANWIDTH=80 man -l -P cat "$p/share/man/man1/skinforge.1" 2>&1)
    printf '%s\n' "$page" | grep -q -- '--scatter-radius' ||
        fail "man -l skinforge.1 does not show render's options: $(printf '%s\n' "$page" | head -n 5)"
fi

# Moved: nothing may point back at the prefix it was installed to.
moved=$work/elsewhere/tree
mkdir -p "$work/elsewhere"
mv "$p" "$moved"
out=$("$moved/bin/skinforge" --version 2>&1)
[ "$out" = "skinforge $version" ] || fail "skinforge --version: '$out', expected 'skinforge $version'"
ldd "$moved/bin/skinforge" | grep -q "libskinforge.so.${version%.*} => $moved/bin/../lib/" ||
    fail "the moved skinforge does not load its own lib/: $(ldd "$moved/bin/skinforge" | grep skinforge)"
run "$moved/bin/skinforge" info || fail "the moved skinforge info"

# The glTF viewer's three.js from share/skinforge/three beside the moved
# library, ahead of the source tree's: the first file is replaced by a
# marker (all of them are made where npm's three was not installed).
three=$moved/share/skinforge/three
sed -n 's/^    "\(\(build\|examples\)\/[A-Za-z0-9_./]*\.js\)",$/\1/p' "$source/export/gltf_viewer.c" |
while read -r file; do
    [ -f "$three/$file" ] && [ "$file" != build/three.module.js ] && continue
    mkdir -p "$(dirname "$three/$file")"
    echo "// test_install: $file" >"$three/$file"
done
if run env -u SKINFORGE_THREE_DIR "$moved/bin/skinforge" export \
       "$moved/share/skinforge/presets/octopus.json" --target gltf --size 64 \
       --out "$work/export"; then
    grep -q '^// test_install: build/three.module.js' "$work/export/gltf/three.module.js" ||
        fail "the moved tree's export did not copy share/skinforge/three's three.module.js"
fi

# examples/ against the moved tree, both ways. The flags are the build's,
# so a Sanitize build's examples carry the sanitizers its library needs.
for way in cmake pkgconfig; do
    folder=$build/tests/examples-$way
    if [ $way = cmake ]; then
        set -- -DCMAKE_PREFIX_PATH="$moved"
    else
        set -- -DSKINFORGE_EXAMPLES_PKGCONFIG=ON
    fi
    PKG_CONFIG_PATH=$moved/lib/pkgconfig run cmake -S "$source/examples" -B "$folder" \
        -DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$cflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" \
        -DCMAKE_BUILD_TYPE=Release "$@" &&
        run cmake --build "$folder" -j 2 || fail "examples/ through $way"
done
grep -q "$moved/lib/libskinforge.so" "$build/tests/examples-cmake/CMakeCache.txt" ||
    grep -rqs "$moved/lib/libskinforge.so" "$build/tests/examples-cmake/CMakeFiles" ||
    fail "examples-cmake did not link the moved tree's library"

# Static links, through pkg-config --static: a C program with a glad of
# its own, and a C++ program with the library's standard templates.
static_libs=$(PKG_CONFIG_PATH=$moved/lib/pkgconfig pkg-config --static --libs skinforge |
              sed "s|-lskinforge\b|$moved/lib/libskinforge.a|")
static_flags=$(PKG_CONFIG_PATH=$moved/lib/pkgconfig pkg-config --cflags skinforge)
for host in static_host.c static_host_cxx.cpp; do
    compiler=$cc
    [ "${host##*.}" = cpp ] && compiler=$cxx
    # shellcheck disable=SC2086 # word splitting wanted: lists of flags
    if run "$compiler" $cflags $static_flags -o "$work/${host%.*}" "$source/tests/$host" \
           $ldflags $static_libs; then
        readelf -d "$work/${host%.*}" | grep -q 'libskinforge' &&
            fail "${host%.*} needs libskinforge.so"
        run "$work/${host%.*}" || fail "${host%.*} did not run"
    fi
done

[ "$failed" -eq 0 ] && echo "test_install: installed, moved to $moved, run and built against"
exit "$failed"
