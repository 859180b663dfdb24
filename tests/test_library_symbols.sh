#!/bin/sh
# test_library_symbols: the library exports its API and nothing else
# (docs/library.md, "API and ABI").
#   libskinforge.so: every symbol `nm -D --defined-only` lists is sf_
#     (the version script cmake/libskinforge.map leaves nothing else, not
#     even _init/_fini, which stay in the dynamic table only as the
#     DT_INIT/DT_FINI entries), and the key entry points are there;
#   libskinforge.a: every defined global symbol is sf_ (the rest made
#     local, cmake/static_library.cmake), the same set as the .so's.
# Usage: test_library_symbols.sh NM LIBSKINFORGE.so LIBSKINFORGE.a
set -u
nm=$1 shared=$2 static=$3
failed=0
fail() { echo "FAIL: $*"; failed=1; }

dynamic=$("$nm" -D --defined-only "$shared" | awk 'NF == 3 { print $3 }' | sort -u) ||
    { echo "FAIL: $nm -D $shared"; exit 1; }
others=$(printf '%s\n' "$dynamic" | grep -v '^sf_')
[ -z "$others" ] || fail "libskinforge.so exports names without sf_:" $others
for name in sf_version sf_version_number sf_session_open sf_renderer_create \
            sf_generator_create sf_generator_run sf_preset_load sf_exporter_create \
            sf_export_prepare sf_export_write_target sf_export_write sf_gl_load sf_error_set; do
    printf '%s\n' "$dynamic" | grep -qx "$name" || fail "libskinforge.so lacks $name"
done

# Defined globals and weak ones (upper-case types but U, and w/v/V/u).
archive=$("$nm" --defined-only "$static" |
          awk 'NF == 3 && $2 ~ /^[A-TV-Zuvw]$/ { print $3 }' | sort -u) ||
    { echo "FAIL: $nm $static"; exit 1; }
others=$(printf '%s\n' "$archive" | grep -v '^sf_')
[ -z "$others" ] || fail "libskinforge.a has global names without sf_:" $(printf '%s\n' "$others" | head -n 20)
[ "$archive" = "$dynamic" ] || fail "libskinforge.a's globals differ from libskinforge.so's:" \
    $(printf '%s\n' "$archive" "$dynamic" | sort | uniq -u | head -n 20)

count=$(printf '%s\n' "$dynamic" | wc -l)
[ "$failed" -eq 0 ] && echo "test_library_symbols: $count sf_ symbols, nothing else, in both libraries"
exit "$failed"
