# Programs that use libskinforge as an application would: a project of its
# own, built against an installed skinforge, never against the source tree
# (tests/test_install.sh builds it both ways, tests/test_examples.c runs
# what it builds):
#
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=PREFIX   # skinforgeConfig.cmake
#   PKG_CONFIG_PATH=PREFIX/lib/pkgconfig \
#     cmake -S examples -B build/examples -DSKINFORGE_EXAMPLES_PKGCONFIG=ON   # skinforge.pc
#
#   generate_maps   a preset to maps on skinforge's headless context, albedo to PNG
#   glfw_host       skinforge in the host's GLFW window, under the host's own UI
#   egl_turntable   a turntable on the host's own headless EGL context
cmake_minimum_required(VERSION 3.25)
project(skinforge_examples C)

option(SKINFORGE_EXAMPLES_PKGCONFIG "find skinforge through pkg-config instead of find_package" OFF)
find_package(PkgConfig REQUIRED) # EGL's pkg-config file either way
if(SKINFORGE_EXAMPLES_PKGCONFIG)
  pkg_check_modules(SKINFORGE REQUIRED IMPORTED_TARGET skinforge)
  set(SKINFORGE_TARGET PkgConfig::SKINFORGE)
else()
  find_package(skinforge 0.2 REQUIRED CONFIG)
  set(SKINFORGE_TARGET skinforge::skinforge)
endif()

# What the hosts bring themselves: libpng for their PNG files, GLFW for a
# window, EGL for a headless context.
find_package(PNG REQUIRED)
find_package(glfw3 3.3 REQUIRED CONFIG)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# The one PNG writer the three share.
add_library(png_write STATIC png_write.c)
target_link_libraries(png_write PUBLIC PNG::PNG)

add_executable(generate_maps generate_maps.c)
target_link_libraries(generate_maps PRIVATE ${SKINFORGE_TARGET} png_write m)

add_executable(glfw_host glfw_host.c)
target_link_libraries(glfw_host PRIVATE ${SKINFORGE_TARGET} png_write glfw m)

add_executable(egl_turntable egl_turntable.c)
target_link_libraries(egl_turntable PRIVATE ${SKINFORGE_TARGET} png_write PkgConfig::EGL m)
