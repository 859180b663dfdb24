# skinforge: procedural skin-material authoring and real-time rendering.
# Build types: Release (default), Debug, Sanitize (ASan + UBSan).
cmake_minimum_required(VERSION 3.25)
# The version is the public header's (include/skinforge.h), so the two
# cannot disagree.
file(STRINGS include/skinforge.h SF_VERSION_LINES REGEX "^#define SF_VERSION_(MAJOR|MINOR|PATCH) ")
string(REGEX REPLACE ".*MAJOR ([0-9]+).*MINOR ([0-9]+).*PATCH ([0-9]+).*" "\\1.\\2.\\3"
       SF_VERSION "${SF_VERSION_LINES}")
project(skinforge VERSION ${SF_VERSION} LANGUAGES C CXX)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SKINFORGE_WERROR "Treat warnings as errors" OFF)
# The libFuzzer targets (tests/fuzz/) in place of the tests: configure a
# build folder of its own with clang (make fuzz: CC=clang, build/fuzz).
# skinforge's own code is instrumented for coverage and checked by ASan and
# UBSan; the libraries it calls (jansson, assimp, OIIO) are Debian's, so
# their crashes show but their code guides nothing.
option(SKINFORGE_FUZZ "Build the libFuzzer targets instead of the tests (clang)" OFF)
if(SKINFORGE_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKINFORGE_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  include(CheckCSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
  check_c_source_compiles(
    "#include <stddef.h>\n#include <stdint.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }"
    SKINFORGE_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT SKINFORGE_HAVE_LIBFUZZER)
    message(FATAL_ERROR "clang cannot link libFuzzer: install Debian's libclang-rt-14-dev "
                        "(scripts/install-deps.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
# C17 plus the POSIX and BSD parts of glibc (strsep, mkdir, popen).
add_compile_definitions(_DEFAULT_SOURCE)
add_compile_options(-Wall -Wextra)
if(SKINFORGE_WERROR)
  add_compile_options(-Werror)
endif()
set(CMAKE_C_FLAGS_SANITIZE "-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined")
set(CMAKE_CXX_FLAGS_SANITIZE "${CMAKE_C_FLAGS_SANITIZE}")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")

# --- Dependencies (notes: OIIO's and OCIO's CMake configs are broken on
# Debian 12, pkg-config works) ------------------------------------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa) # header only: loaded at run time
find_package(assimp CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Dear ImGui's GLFW and OpenGL 3 backends ship as sources with libimgui-dev;
# they are built here, loading GL through our glad instead of their own.
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp
            ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(imgui_backends PUBLIC ${IMGUI_INCLUDEDIR}/backends)
target_compile_definitions(imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM GLFW_INCLUDE_NONE)
target_compile_options(imgui_backends PRIVATE -include glad/gl.h -w)
target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI glad glfw)

# --- glad 2: GL 4.5 core and EGL 1.5 loaders, generated into the build tree
# at configure time from Debian's python3-glad (offline, --reproducible). ----
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(GLAD_PYTHON /usr/bin/python3)
if(NOT EXISTS ${GLAD_DIR}/src/gl.c OR NOT EXISTS ${GLAD_DIR}/src/egl.c)
  execute_process(
    COMMAND ${GLAD_PYTHON} -m glad --quiet --reproducible --api gl:core=4.5
            --extensions GL_ARB_bindless_texture,GL_NVX_gpu_memory_info
            --out-path ${GLAD_DIR} c
    RESULT_VARIABLE glad_gl_result)
  execute_process(
    COMMAND ${GLAD_PYTHON} -m glad --quiet --reproducible --api egl=1.5
            --extensions EGL_EXT_platform_base,EGL_EXT_platform_device,EGL_EXT_device_base,EGL_EXT_device_enumeration,EGL_EXT_device_query,EGL_MESA_platform_surfaceless,EGL_KHR_surfaceless_context,EGL_KHR_create_context
            --out-path ${GLAD_DIR} c --loader
    RESULT_VARIABLE glad_egl_result)
  if(NOT glad_gl_result EQUAL 0 OR NOT glad_egl_result EQUAL 0)
    message(FATAL_ERROR "glad generation failed: install python3-glad (scripts/install-deps.sh)")
  endif()
endif()
# Hidden: the library's GL functions are its own, and a program that links
# it loads its own (the preview and the examples do).
add_library(glad STATIC ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/src/egl.c)
target_include_directories(glad PUBLIC ${GLAD_DIR}/include)
target_link_libraries(glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_compile_options(glad PRIVATE -w)

# --- Embedded files: shaders, the built-in OCIO config and the default
# skins (presets) travel inside the binary, so skinforge runs from anywhere. --
file(GLOB EMBEDDED_FILES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/shaders/*.glsl
     ${CMAKE_SOURCE_DIR}/shaders/*/*.glsl
     ${CMAKE_SOURCE_DIR}/platform/colour/*.ocio
     ${CMAKE_SOURCE_DIR}/export/*.html
     ${CMAKE_SOURCE_DIR}/presets/human.json
     ${CMAKE_SOURCE_DIR}/presets/octopus.json)
set(EMBEDDED_C ${CMAKE_BINARY_DIR}/embedded_files.c)
set(EMBEDDED_LIST ${CMAKE_BINARY_DIR}/embedded_files.list)
# Written only when the list changes, and a dependency: a file added to the
# globs is embedded at the next build even when it is older than the output.
file(CONFIGURE OUTPUT ${EMBEDDED_LIST} CONTENT "${EMBEDDED_FILES}" @ONLY)
add_custom_command(
  OUTPUT ${EMBEDDED_C}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${EMBEDDED_C} -DROOT=${CMAKE_SOURCE_DIR}
          -DLIST=${EMBEDDED_LIST} -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${EMBEDDED_FILES} ${EMBEDDED_LIST} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding shaders and colour config")

# --- The library, libskinforge: platform/ (contexts, files, images,
# colour), renderer/ (mesh and maps to frame), generator/ (preset to maps),
# export/ (maps to other engines' files), session/ (all of them open at
# once). Its API is include/ (docs/library.md); the rest is internal. ---------
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS
     platform/*.c platform/*.cpp renderer/*.c generator/*.c export/*.c session/*.c)

# The generator's node registry: every generator/nodes/NAME.c, listed by
# CMake, so adding a node type touches no other file.
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS generator/nodes/*.c)
set(NODE_LIST ${CMAKE_BINARY_DIR}/node_types.list)
file(WRITE ${NODE_LIST} "${NODE_SOURCES}")
set(NODE_REGISTRY_C ${CMAKE_BINARY_DIR}/node_registry.c)
add_custom_command(
  OUTPUT ${NODE_REGISTRY_C}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${NODE_REGISTRY_C} -DLIST=${NODE_LIST}
          -P ${CMAKE_SOURCE_DIR}/cmake/node_registry.cmake
  DEPENDS ${NODE_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/node_registry.cmake
  COMMENT "Listing the generator's node types")

# Compiled once, hidden but for the public headers' declarations
# (include/skinforge/sf_api.h), and linked twice: the shared library
# (what is installed, what the command line uses) and skinforge_core, a
# static archive of the same objects for the tests and fuzz targets, which
# reach internals.
add_library(skinforge_objects OBJECT ${CORE_SOURCES} ${NODE_SOURCES} ${NODE_REGISTRY_C}
            ${EMBEDDED_C})
set_target_properties(skinforge_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(skinforge_objects PUBLIC include include/skinforge
  platform renderer generator export session)
target_include_directories(skinforge_objects PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(skinforge_objects PUBLIC
  glad PkgConfig::OIIO PkgConfig::OCIO PkgConfig::JANSSON assimp::assimp glfw m)
# The glTF viewer's three.js, as scripts/install-deps.sh installs it: the
# build tree's last resort (export/gltf_viewer.c), and what is installed.
set(SKINFORGE_THREE_SOURCE ${CMAKE_SOURCE_DIR}/scripts/export/node_modules/three)
target_compile_definitions(skinforge_objects PRIVATE GLFW_INCLUDE_NONE
  SKINFORGE_THREE_DIR="${SKINFORGE_THREE_SOURCE}")

add_library(skinforge_core STATIC $<TARGET_OBJECTS:skinforge_objects>)
target_link_libraries(skinforge_core PUBLIC skinforge_objects)

# The API alone: what a client of the library compiles against, in the
# build tree and installed (skinforge::skinforge links it).
add_library(skinforge_api INTERFACE)
target_include_directories(skinforge_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include/skinforge>
  $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/skinforge>)
target_link_libraries(skinforge_api INTERFACE PkgConfig::JANSSON)

# (Not in the fuzz build: clang's sanitizer runtimes live in the
# executable, and the fuzz targets link the static archive anyway.)
if(NOT SKINFORGE_FUZZ)
add_library(skinforge_shared SHARED $<TARGET_OBJECTS:skinforge_objects>)
set_target_properties(skinforge_shared PROPERTIES OUTPUT_NAME skinforge
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(skinforge_shared PRIVATE
  glad PkgConfig::OIIO PkgConfig::OCIO PkgConfig::JANSSON assimp::assimp glfw m)
target_link_libraries(skinforge_shared PUBLIC skinforge_api)
target_link_options(skinforge_shared PRIVATE -Wl,--no-undefined
  -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/libskinforge.map)
set_target_properties(skinforge_shared PROPERTIES
  LINK_DEPENDS ${CMAKE_SOURCE_DIR}/cmake/libskinforge.map)
endif()

# The command line and the preview window it opens (cli/, preview/): two
# clients of the library's API (include/ is all they compile against).
# They call GL themselves (the preview's panel) through their own loader.
# Compiled once and linked twice: the skinforge program, on the shared
# library, and skinforge_cli, a static archive on skinforge_core for the
# fuzz targets (they reach the preview's script reader and internals; one
# copy of the library in a program, never two).
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.c preview/*.c preview/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_SOURCE_DIR}/cli/main.c)
add_library(skinforge_cli_objects OBJECT ${CLI_SOURCES})
target_include_directories(skinforge_cli_objects PUBLIC cli preview)
target_link_libraries(skinforge_cli_objects PUBLIC skinforge_api glad glfw imgui_backends)

add_executable(skinforge cli/main.c $<TARGET_OBJECTS:skinforge_cli_objects>)
if(SKINFORGE_FUZZ)
  target_link_libraries(skinforge PRIVATE skinforge_cli_objects skinforge_core)
else()
  target_link_libraries(skinforge PRIVATE skinforge_cli_objects skinforge_shared)
endif()
# Installed, the program finds the library beside it, wherever the tree is.
set_target_properties(skinforge PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")

add_library(skinforge_cli STATIC $<TARGET_OBJECTS:skinforge_cli_objects>)
target_link_libraries(skinforge_cli PUBLIC skinforge_cli_objects skinforge_core)

# What `cmake --install` puts where (docs/library.md, "Install"); the fuzz
# build installs nothing.
if(NOT SKINFORGE_FUZZ)
  include(cmake/install.cmake)
endif()

# --- Tests -------------------------------------------------------------------
enable_testing()
if(SKINFORGE_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(tests)
endif()
