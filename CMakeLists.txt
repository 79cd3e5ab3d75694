cmake_minimum_required(VERSION 3.22...3.25)
project(nutate VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NUTATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NUTATE_TSAN "Build with ThreadSanitizer (the thread rules: .ci/run)" OFF)
option(NUTATE_WERROR "Treat warnings as errors" ON)

find_package(PkgConfig REQUIRED)
# OSMesa's header is optional (cmake/part_egl.cmake: EGL's headers are required instead).
pkg_check_modules(OSMESA QUIET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)  # cairo-ft's own library
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig) # finding fonts (src/core/fonts.c)
# Text shaping and layout (src/core/text.c): Pango over HarfBuzz, drawn through Cairo; pangoft2
# for a font map over a private fontconfig configuration (font files given by path).
pkg_check_modules(PANGO REQUIRED IMPORTED_TARGET pangocairo pangoft2)
find_package(Threads REQUIRED)

set(NT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wstrict-prototypes -Wmissing-prototypes)
if(NUTATE_WERROR)
  list(APPEND NT_WARNINGS -Werror)
endif()
# POSIX.1-2008 everywhere (strnlen, clock_gettime, getpid, pthreads), on top of strict C17.
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(NUTATE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(NUTATE_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Embedded files: presets (examples/*.ini) and shaders (shaders/*.glsl), one source of truth.
set(NT_GEN "${CMAKE_BINARY_DIR}/generated")
file(GLOB NT_PRESET_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/examples/*.ini")
file(GLOB NT_SHADER_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/shaders/*.glsl")
function(nt_embed out symbol)
  add_custom_command(OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${out} -DSYMBOL=${symbol} "-DFILES=${ARGN}"
            -P "${CMAKE_SOURCE_DIR}/cmake/embed.cmake"
    DEPENDS ${ARGN} "${CMAKE_SOURCE_DIR}/cmake/embed.cmake"
    COMMENT "Embedding ${symbol}" VERBATIM)
endfunction()
nt_embed("${NT_GEN}/presets.c" nt_embedded_presets ${NT_PRESET_FILES})
# include/nutate/version.h: NT_VERSION_MAJOR, _MINOR, _PATCH and _STRING from project(VERSION).
configure_file("${CMAKE_SOURCE_DIR}/cmake/version.h.in" "${CMAKE_BINARY_DIR}/include/nutate/version.h" @ONLY)
nt_embed("${NT_GEN}/shaders.c" nt_embedded_shaders ${NT_SHADER_FILES})

# The library: every module under src/ except the command-line front end, compiled once
# (position-independent, symbols hidden unless a public header marks them NT_API) into the
# object library nutate_lib, from which the static (libnutate.a) and the shared (libnutate.so,
# cmake/part_install.cmake) libraries are made. Usage requirements attach to nutate_lib; the
# command, tests and benchmarks link the static library, so they may use internal symbols.
file(GLOB_RECURSE NT_LIB_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/*.c")
list(FILTER NT_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(nutate_lib OBJECT ${NT_LIB_SOURCES} "${NT_GEN}/presets.c" "${NT_GEN}/shaders.c")
set_target_properties(nutate_lib PROPERTIES POSITION_INDEPENDENT_CODE ON
                      C_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(nutate_lib PUBLIC "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>"
                           "$<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>"
                           PRIVATE "${CMAKE_SOURCE_DIR}/src/core")
target_compile_options(nutate_lib PRIVATE ${NT_WARNINGS})
target_compile_definitions(nutate_lib PUBLIC NUTATE_VERSION="${PROJECT_VERSION}"
                           PRIVATE NUTATE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# OSMesa and FFmpeg: headers only. They are dlopen'ed when a verb needs them
# (src/render/backend_osmesa.c, src/output/av_api.c): linked, they cost every process ~40 ms
# of dynamic linking before main. No public header includes them.
target_include_directories(nutate_lib PUBLIC ${OSMESA_INCLUDE_DIRS} ${FFMPEG_INCLUDE_DIRS})
target_link_libraries(nutate_lib PUBLIC PkgConfig::PNG
                      PkgConfig::CGLM PkgConfig::INIH PkgConfig::CAIRO PkgConfig::GSL
                      PkgConfig::FREETYPE PkgConfig::FONTCONFIG PkgConfig::PANGO Threads::Threads m ${CMAKE_DL_LIBS})
add_library(nutate_static STATIC)
set_target_properties(nutate_static PROPERTIES OUTPUT_NAME nutate)
target_link_libraries(nutate_static PUBLIC "$<BUILD_INTERFACE:nutate_lib>")

# The command.
file(GLOB NT_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/cli/*.c")
add_executable(nutate ${NT_CLI_SOURCES})
target_compile_options(nutate PRIVATE ${NT_WARNINGS})
target_include_directories(nutate PRIVATE "${CMAKE_SOURCE_DIR}/src")
target_link_libraries(nutate PRIVATE nutate_static)

# Benchmarks: bench/*.c, one program each.
file(GLOB NT_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/bench/*.c")
foreach(src IN LISTS NT_BENCH_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_compile_options(${name} PRIVATE ${NT_WARNINGS})
  target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/src")
  target_compile_definitions(${name} PRIVATE NUTATE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE nutate_static)
endforeach()

# C API examples: examples/api/*.c, one program each, each run by the test suite.
file(GLOB NT_API_EXAMPLES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/examples/api/*.c")

# Tests: tests/test_*.c are C programs (one test each); tests/test_*.sh drive the command.
include(CTest)
if(BUILD_TESTING)
  file(GLOB NT_TEST_C CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/test_*.c")
  foreach(src IN LISTS NT_TEST_C)
    get_filename_component(name "${src}" NAME_WE)
    add_executable(${name} "${src}")
    target_compile_options(${name} PRIVATE ${NT_WARNINGS})
    target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/src" "${CMAKE_SOURCE_DIR}/tests")
    target_link_libraries(${name} PRIVATE nutate_static)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "NUTATE_SOURCE_DIR=${CMAKE_SOURCE_DIR};NUTATE=$<TARGET_FILE:nutate>")
  endforeach()
  foreach(src IN LISTS NT_API_EXAMPLES)
    get_filename_component(name "${src}" NAME_WE)
    add_executable(example_${name} "${src}")
    target_compile_options(example_${name} PRIVATE ${NT_WARNINGS})
    target_link_libraries(example_${name} PRIVATE nutate_static)
    add_test(NAME example_${name} COMMAND example_${name} WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  endforeach()
  file(GLOB NT_TEST_SH CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/test_*.sh")
  foreach(src IN LISTS NT_TEST_SH)
    get_filename_component(name "${src}" NAME_WE)
    add_test(NAME ${name} COMMAND bash "${src}" WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "NUTATE_SOURCE_DIR=${CMAKE_SOURCE_DIR};NUTATE=$<TARGET_FILE:nutate>;NUTATE_BUILD_DIR=${CMAKE_BINARY_DIR}")
  endforeach()
endif()

# Optional per-feature CMake (the image-test module, install rules) lives in cmake/*.cmake
# files that register themselves here.
file(GLOB NT_CMAKE_PARTS CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/cmake/part_*.cmake")
foreach(part IN LISTS NT_CMAKE_PARTS)
  include("${part}")
endforeach()
