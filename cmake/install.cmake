# What `cmake --install BUILD --prefix P` puts under P (docs/library.md,
# "Install"): a relocatable tree. Its paths are fixed (lib/, not Debian's
# multiarch lib/x86_64-linux-gnu) because the program's RPATH
# ($ORIGIN/../lib) and the library's three.js lookup (lib/../share) count
# on them.

# --- The static library: one relocatable object, only sf_ global ---------
# A static archive of the objects would leave every internal function and
# glad's loader global (hidden visibility only applies to shared objects),
# so a program with its own glad would not link. Linked into one object
# (with glad), every symbol but those libskinforge.so exports is made local.
set(SKINFORGE_STATIC ${CMAKE_BINARY_DIR}/libskinforge.a)
set(SKINFORGE_STATIC_OBJECTS ${CMAKE_BINARY_DIR}/libskinforge-objects.list)
file(GENERATE OUTPUT ${SKINFORGE_STATIC_OBJECTS}
     CONTENT "$<JOIN:$<TARGET_OBJECTS:skinforge_objects>,\n>\n")
add_custom_command(
  OUTPUT ${SKINFORGE_STATIC}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SKINFORGE_STATIC} -DOBJECTS=${SKINFORGE_STATIC_OBJECTS}
          -DGLAD=$<TARGET_FILE:glad> -DSHARED=$<TARGET_FILE:skinforge_shared>
          -DLD=${CMAKE_LINKER} -DNM=${CMAKE_NM} -DOBJCOPY=${CMAKE_OBJCOPY} -DAR=${CMAKE_AR}
          -P ${CMAKE_SOURCE_DIR}/cmake/static_library.cmake
  DEPENDS skinforge_objects glad skinforge_shared ${SKINFORGE_STATIC_OBJECTS}
          ${CMAKE_SOURCE_DIR}/cmake/static_library.cmake
  COMMENT "Linking libskinforge.a: one object, only the sf_ API global")
add_custom_target(skinforge_static ALL DEPENDS ${SKINFORGE_STATIC})

# --- The man page, from the program's own help (Debian's help2man) ---------
find_program(HELP2MAN help2man)
if(NOT HELP2MAN)
  message(FATAL_ERROR "help2man makes the man page: install it (scripts/install-deps.sh)")
endif()
set(SKINFORGE_MAN ${CMAKE_BINARY_DIR}/skinforge.1)
add_custom_command(
  OUTPUT ${SKINFORGE_MAN}
  COMMAND ${CMAKE_COMMAND} -DSKINFORGE=$<TARGET_FILE:skinforge> -DHELP2MAN=${HELP2MAN}
          -DOUTPUT=${SKINFORGE_MAN} -P ${CMAKE_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS skinforge ${CMAKE_SOURCE_DIR}/cmake/man_page.cmake
  COMMENT "Writing the man page skinforge.1 (help2man)")
add_custom_target(skinforge_man ALL DEPENDS ${SKINFORGE_MAN})

# --- Install rules ------------------------------------------------------------
set_target_properties(skinforge_shared PROPERTIES EXPORT_NAME skinforge)
set_target_properties(skinforge_api PROPERTIES EXPORT_NAME api)
install(TARGETS skinforge_shared skinforge_api EXPORT skinforgeTargets
        LIBRARY DESTINATION lib)
install(TARGETS skinforge RUNTIME DESTINATION bin)
install(FILES ${SKINFORGE_STATIC} DESTINATION lib)
install(FILES include/skinforge.h DESTINATION include)
install(DIRECTORY include/skinforge DESTINATION include FILES_MATCHING PATTERN "*.h")
install(FILES ${SKINFORGE_MAN} DESTINATION share/man/man1)
file(GLOB SKINFORGE_DOCS CONFIGURE_DEPENDS docs/*.md)
install(FILES ${SKINFORGE_DOCS} DESTINATION share/doc/skinforge)
# The presets and the images they name (presets/blended.json's sources);
# human and octopus are also embedded, the rest are read from files.
file(GLOB SKINFORGE_PRESETS CONFIGURE_DEPENDS presets/*.json)
install(FILES ${SKINFORGE_PRESETS} DESTINATION share/skinforge/presets)
install(DIRECTORY presets/images DESTINATION share/skinforge/presets OPTIONAL)
# The built-in OCIO config is embedded; the file is installed for OCIO=
# and for other tools to open the same colour spaces.
file(GLOB SKINFORGE_OCIO CONFIGURE_DEPENDS platform/colour/*.ocio)
install(FILES ${SKINFORGE_OCIO} DESTINATION share/skinforge/colour)
# The glTF viewer's three.js files, as export/gltf_viewer.c lists them (the
# one list), kept at their paths in the npm package, with its licence. Where
# npm has not installed them, the installed export says so when asked for
# the viewer.
file(STRINGS export/gltf_viewer.c SKINFORGE_THREE_FILES
     REGEX "^    \"(build|examples)/[A-Za-z0-9_./]+\\.js\",$")
list(TRANSFORM SKINFORGE_THREE_FILES REPLACE "^    \"([^\"]+)\",$" "\\1")
if(NOT SKINFORGE_THREE_FILES)
  message(FATAL_ERROR "no three.js file list found in export/gltf_viewer.c")
endif()
if(EXISTS ${SKINFORGE_THREE_SOURCE}/package.json)
  foreach(file IN LISTS SKINFORGE_THREE_FILES ITEMS LICENSE package.json)
    get_filename_component(folder ${file} DIRECTORY)
    install(FILES ${SKINFORGE_THREE_SOURCE}/${file} DESTINATION share/skinforge/three/${folder})
  endforeach()
else()
  message(STATUS "No three.js in ${SKINFORGE_THREE_SOURCE} (scripts/install-deps.sh): "
                 "the installed tree's glTF export will lack its viewer page")
endif()

# --- Package config (find_package) and pkg-config -----------------------------
include(CMakePackageConfigHelpers)
# While the major version is 0 every minor may break the ABI (the SONAME is
# MAJOR.MINOR), so find_package(skinforge 0.2) accepts 0.2.x only; from
# 1.0 a minor only adds.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(SKINFORGE_COMPATIBILITY SameMinorVersion)
else()
  set(SKINFORGE_COMPATIBILITY SameMajorVersion)
endif()
set(SKINFORGE_CMAKE_DIR lib/cmake/skinforge)
configure_package_config_file(cmake/skinforgeConfig.cmake.in
  ${CMAKE_BINARY_DIR}/skinforgeConfig.cmake INSTALL_DESTINATION ${SKINFORGE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/skinforgeConfigVersion.cmake
  COMPATIBILITY ${SKINFORGE_COMPATIBILITY})
install(EXPORT skinforgeTargets NAMESPACE skinforge:: DESTINATION ${SKINFORGE_CMAKE_DIR})
install(FILES ${CMAKE_BINARY_DIR}/skinforgeConfig.cmake
              ${CMAKE_BINARY_DIR}/skinforgeConfigVersion.cmake
        DESTINATION ${SKINFORGE_CMAKE_DIR})
configure_file(cmake/skinforge.pc.in ${CMAKE_BINARY_DIR}/skinforge.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/skinforge.pc DESTINATION lib/pkgconfig)
