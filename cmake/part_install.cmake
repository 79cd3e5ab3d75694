# Install: what a C user gets from `cmake --install build --prefix P`:
#   include/nutate/*.h                       the public API (standard headers only)
#   lib/libnutate.a, lib/libnutate.so.*      static and shared, from the same objects (nutate_lib)
#   lib/pkgconfig/nutate.pc                  pkg-config (Requires.private for static linking)
#   lib/cmake/nutate/                        find_package(nutate): nutate::nutate (shared),
#                                            nutate::static, nutate::cli (the command),
#                                            nutate_add_image_test() (NutateImageTest.cmake)
#   bin/nutate, share/man/man1/nutate.1, share/bash-completion/completions/nutate,
#   share/doc/nutate/LICENSE
# tests/test_install.sh installs into a temporary prefix and builds the examples against it with the
# README's lines.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# While the major version is 0, every minor version may break the ABI: the SONAME carries it.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(NT_SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
  set(NT_VERSION_COMPAT SameMinorVersion)
else()
  set(NT_SOVERSION "${PROJECT_VERSION_MAJOR}")
  set(NT_VERSION_COMPAT SameMajorVersion)
endif()

add_library(nutate_shared SHARED)
target_link_libraries(nutate_shared PRIVATE nutate_lib)
set_target_properties(nutate_shared PROPERTIES OUTPUT_NAME nutate EXPORT_NAME nutate
                      VERSION "${PROJECT_VERSION}" SOVERSION "${NT_SOVERSION}")
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE AND NOT NUTATE_SANITIZE)
  # Every symbol the library uses is resolved at its own link, not by whoever loads it.
  target_link_options(nutate_shared PRIVATE "LINKER:--no-undefined")
endif()
set_target_properties(nutate_static PROPERTIES EXPORT_NAME static)
set_target_properties(nutate PROPERTIES EXPORT_NAME cli)

# What the installed targets need from the consumer's side: the public headers, and, for the
# static library, the libraries its objects call (nm -u libnutate.a: libpng, cairo, FreeType,
# fontconfig, Pango (pangocairo, pangoft2, pango, gobject, glib, harfbuzz), GSL, inih, pthreads,
# libdl, libm; cglm is header-only math, OSMesa and FFmpeg are dlopen'ed).
set(NT_STATIC_DEPS ${PNG_LIBRARIES} ${PANGO_LIBRARIES} ${CAIRO_LIBRARIES} ${FREETYPE_LIBRARIES} ${FONTCONFIG_LIBRARIES} ${GSL_LIBRARIES}
    ${INIH_LIBRARIES} ${CMAKE_DL_LIBS} m)
list(REMOVE_DUPLICATES NT_STATIC_DEPS)
foreach(t nutate_shared nutate_static)
  target_include_directories(${t} INTERFACE "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
endforeach()
target_link_libraries(nutate_static INTERFACE "$<INSTALL_INTERFACE:${NT_STATIC_DEPS};Threads::Threads>")
# The headers' own needs, for both: vecmath.h's inline functions call sqrt, acos, ... (libm).
# pkg-config's Libs carries the same -lm (cmake/nutate.pc.in).
target_link_libraries(nutate_shared INTERFACE m)

add_library(nutate::nutate ALIAS nutate_shared)
add_library(nutate::static ALIAS nutate_static)
add_executable(nutate::cli ALIAS nutate)

install(TARGETS nutate_shared nutate_static nutate EXPORT nutateTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY "${CMAKE_SOURCE_DIR}/include/nutate" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES "${CMAKE_BINARY_DIR}/include/nutate/version.h" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nutate)

set(NUTATE_INSTALL_BINDIR ${CMAKE_INSTALL_BINDIR})
set(NUTATE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/nutate)
install(EXPORT nutateTargets NAMESPACE nutate:: DESTINATION ${NUTATE_INSTALL_CMAKEDIR})
configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/nutateConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/cmake/nutateConfig.cmake"
  INSTALL_DESTINATION ${NUTATE_INSTALL_CMAKEDIR}
  PATH_VARS NUTATE_INSTALL_BINDIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/cmake/nutateConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${NT_VERSION_COMPAT})
install(FILES "${CMAKE_BINARY_DIR}/cmake/nutateConfig.cmake"
              "${CMAKE_BINARY_DIR}/cmake/nutateConfigVersion.cmake"
              "${CMAKE_SOURCE_DIR}/cmake/NutateImageTest.cmake"
              "${CMAKE_SOURCE_DIR}/cmake/NutateImageTestRun.cmake"
        DESTINATION ${NUTATE_INSTALL_CMAKEDIR})

# pkg-config, relocatable: the prefix is found from the .pc file's own directory, so the same
# file works under whatever --prefix the install was given.
file(RELATIVE_PATH NT_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" NT_PC_UP "${NT_PC_UP}")
set(NT_PC_LIBS_PRIVATE "-pthread")
foreach(lib ${CMAKE_DL_LIBS} m)
  string(APPEND NT_PC_LIBS_PRIVATE " -l${lib}")
endforeach()
configure_file("${CMAKE_SOURCE_DIR}/cmake/nutate.pc.in" "${CMAKE_BINARY_DIR}/nutate.pc" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/nutate.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(FILES "${CMAKE_SOURCE_DIR}/docs/nutate.1" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES "${CMAKE_SOURCE_DIR}/scripts/nutate-completion.bash"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME nutate)
install(FILES "${CMAKE_SOURCE_DIR}/LICENSE" "${CMAKE_SOURCE_DIR}/README.md"
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
