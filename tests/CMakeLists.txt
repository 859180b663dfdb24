# Every tests/test_*.c is one CTest test, linked with the library and the
# small helpers in test_util.c. Tests that need a GL context take it from
# SKINFORGE_GL (CI: osmesa, the software path every machine has).
add_library(skinforge_test_util STATIC test_util.c)
target_link_libraries(skinforge_test_util PUBLIC skinforge_core)
get_filename_component(SHARED_ASSETS ${CMAKE_SOURCE_DIR}/../shared/assets ABSOLUTE)
target_compile_definitions(skinforge_test_util PUBLIC
  SKINFORGE_EXE="$<TARGET_FILE:skinforge>"
  SKINFORGE_SHARED_ASSETS="${SHARED_ASSETS}"
  SKINFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SKINFORGE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
list(REMOVE_ITEM TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_util.c)
# Tests of the window (the preview) run under Xvfb where Debian's xvfb is
# installed; without it they find no display and skip, saying so.
find_program(XVFB_RUN xvfb-run)
set(WINDOW_TESTS test_preview test_examples)
# ASan's quarantine of freed memory, 16 MiB instead of its 256: with the
# default, one render of a 64x48 sphere held 12.6 GB resident (Mesa's
# llvmpipe frees and allocates large blocks each pass; the resident size
# grew with the quarantine, 4.3 GB at 64 MiB, 1.2 GB at none), so two
# tests at once could meet the kernel's OOM killer on a 23 GB machine.
#
# intercept_tls_get_addr=0: up to GCC 13 and LLVM 16 the sanitizer
# runtime's __tls_get_addr interceptor takes a dynamic TLS block whose start
# is 16 bytes past a 4 KiB boundary for one with glibc 2.19's header, and
# reads a bogus range from the words before it; LeakSanitizer's tracer then
# dies scanning it at exit ("Tracer caught signal 11", addr=0x2f40 in CI's
# test_gpu_limits and test_gtao, 0x2c48 in eic/EICrecon#1043). It looked
# like a flake because the block's offset is chance (google/sanitizers#1322).
# Mesa's threads are the users of dynamic TLS here, and their allocations
# are suppressed anyway (lsan.supp).
set(ASAN_ENVIRONMENT)
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set(ASAN_ENVIRONMENT "ASAN_OPTIONS=quarantine_size_mb=16:intercept_tls_get_addr=0;")
endif()
foreach(source IN LISTS TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE skinforge_test_util)
  add_dependencies(${name} skinforge)
  set(command ${name})
  if(name IN_LIST WINDOW_TESTS AND XVFB_RUN)
    # -noreset: the root window's properties (test_preview's Xft.dpi) stay
    # when the client that set them disconnects.
    set(command ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" $<TARGET_FILE:${name}>)
  endif()
  add_test(NAME ${name} COMMAND ${command})
  # A test that finds a part missing (a shared asset, a backend) prints
  # "SKIP: why" and exits 77; CTest then reports it as skipped, not passed.
  # print_suppressions=0: the list of suppressed leaks LeakSanitizer prints
  # at exit would follow the CLI's one-line errors that tests check.
  # SKINFORGE_CACHE_DIR: the CLI's mesh bakes are kept in the build tree,
  # shared by the tests (a model baked once), never in the user's home.
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77
    ENVIRONMENT "${ASAN_ENVIRONMENT}LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1;SKINFORGE_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/tmp/bake-cache")
endforeach()

# The examples (examples/) as test_install builds them against the
# installed library, into examples-cmake and examples-pkgconfig here: that
# test is the fixture that makes them (without it, test_examples skips).
target_compile_definitions(test_examples PRIVATE
  SKINFORGE_EXAMPLES_DIR="${CMAKE_CURRENT_BINARY_DIR}/examples")
set_tests_properties(test_examples PROPERTIES FIXTURES_REQUIRED skinforge_examples)

# The glTF export's browser test: test_export_gltf's second mode opens the
# viewer page in headless chromium (scripts/export/screenshot_view.mjs).
add_test(NAME test_export_gltf_view COMMAND test_export_gltf --view)
set_tests_properties(test_export_gltf_view PROPERTIES SKIP_RETURN_CODE 77
  ENVIRONMENT "${ASAN_ENVIRONMENT}LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;SKINFORGE_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/tmp/bake-cache")

# One test per GL backend: each runs where the backend can start and says
# "SKIP: why" (CTest: skipped) where it cannot. The window backend needs a
# display: Xvfb where Debian's xvfb is installed (scripts/install-deps.sh).
foreach(backend egl osmesa glfw)
  set(command $<TARGET_FILE:test_gl_backends> ${backend})
  if(backend STREQUAL "glfw" AND XVFB_RUN)
    set(command ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${command})
  endif()
  add_test(NAME test_gl_backend_${backend} COMMAND ${command})
  set_tests_properties(test_gl_backend_${backend} PROPERTIES SKIP_RETURN_CODE 77
    ENVIRONMENT "${ASAN_ENVIRONMENT}LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endforeach()

# The soak's short run (scripts/soak.py; make soak runs 10,000 frames):
# 500 frames of the preview offscreen, checked for GL errors, memory growth
# and GL objects made. Not in the Sanitize build: ASan's quarantine and
# allocator caches grow resident memory by design.
find_program(PYTHON3 python3)
if(PYTHON3 AND NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  add_test(NAME soak_500 COMMAND ${PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/soak.py
           --skinforge $<TARGET_FILE:skinforge> --frames 500 --work ${CMAKE_CURRENT_BINARY_DIR}/tmp/soak)
endif()

# The fuzz targets, replayed on their seeds and regressions (tests/fuzz/).
add_subdirectory(fuzz)

# The library as installed (docs/library.md): its exported symbols, and an
# install into a fresh prefix, moved, run, and built against by examples/
# both ways (find_package and pkg-config) and by a static link. The
# examples it builds are test_examples' (FIXTURES_REQUIRED
# skinforge_examples). In the Sanitize build the examples and the static
# host are compiled with the same sanitizers as the library they link.
find_program(SH sh REQUIRED)
add_test(NAME test_library_symbols COMMAND ${SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_library_symbols.sh
         ${CMAKE_NM} $<TARGET_FILE:skinforge_shared> ${SKINFORGE_STATIC})
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
add_test(NAME test_install COMMAND ${SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh
         ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION} ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER}
         "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${build_type}}" "${CMAKE_EXE_LINKER_FLAGS_${build_type}}")
set_tests_properties(test_install PROPERTIES FIXTURES_SETUP skinforge_examples
  SKIP_RETURN_CODE 77 TIMEOUT 600
  ENVIRONMENT "${ASAN_ENVIRONMENT}LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;SKINFORGE_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/tmp/bake-cache")
