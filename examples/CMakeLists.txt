# Programs that use libskinforge as an installed library would: a project
# of their own, built against an installed tree (tests/test_install.sh
# builds it both ways), never against the source tree.
cmake_minimum_required(VERSION 3.25)
project(skinforge_examples C)

option(SKINFORGE_EXAMPLES_PKGCONFIG "find skinforge through pkg-config instead of find_package" OFF)
if(SKINFORGE_EXAMPLES_PKGCONFIG)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SKINFORGE REQUIRED IMPORTED_TARGET skinforge)
  set(SKINFORGE_TARGET PkgConfig::SKINFORGE)
else()
  find_package(skinforge 0.2 REQUIRED CONFIG)
  set(SKINFORGE_TARGET skinforge::skinforge)
endif()

add_executable(version version.c)
target_link_libraries(version PRIVATE ${SKINFORGE_TARGET})
