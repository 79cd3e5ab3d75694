# The fuzzers (fuzz/*.c, libFuzzer): the scenario parser with --set, the PNG reader and the
# video reader of `compare`, and the whole command line (fuzz_cli: argv and environment). Built only in a configure of their own, with clang:
#
#   CC=clang-14 cmake -S . -B build-fuzz -G Ninja -DNUTATE_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz --target fuzzers
#   build-fuzz/fuzz_scenario -max_total_time=30 build-fuzz/corpus/scenario
#
# The whole library is built with the fuzzer's coverage instrumentation and ASan + UBSan, so a
# finding anywhere under the harness (parse, validate, model set-up, decoders' callers) counts.
# `fuzz_corpus` seeds build-fuzz/corpus/<name>/ from examples/*.ini and the test inputs.
option(NUTATE_FUZZ "Build the libFuzzer harnesses (fuzz/*.c); needs clang" OFF)
if(NUTATE_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NUTATE_FUZZ needs clang (CC=clang-14): libFuzzer is clang's")
  endif()
  set(NT_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  target_compile_options(nutate_lib PRIVATE ${NT_FUZZ_FLAGS})
  # everything else linking the library (the command, tests) needs the sanitizers' runtime
  target_link_options(nutate_lib INTERFACE -fsanitize=address,undefined)
  file(GLOB NT_FUZZ_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/fuzz/fuzz_*.c")
  add_custom_target(fuzzers)
  foreach(src IN LISTS NT_FUZZ_SOURCES)
    get_filename_component(name "${src}" NAME_WE)
    add_executable(${name} "${src}")
    target_compile_options(${name} PRIVATE ${NT_WARNINGS} -fsanitize=fuzzer,address,undefined
                           -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE nutate_lib)
    target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/src") # core's private helpers
    add_dependencies(fuzzers ${name})
  endforeach()
  # fuzz_cli runs the command itself (built here with the same sanitizers)
  target_compile_definitions(fuzz_cli PRIVATE NT_FUZZ_NUTATE="$<TARGET_FILE:nutate>"
                             NT_FUZZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(fuzz_cli nutate)
  add_custom_target(fuzz_corpus
    COMMAND bash "${CMAKE_SOURCE_DIR}/fuzz/make_corpus.sh" "${CMAKE_BINARY_DIR}/corpus"
    COMMENT "Seeding the fuzz corpora" VERBATIM)
endif()

# In every build: each harness replayed over its seeds and its regression inputs
# (fuzz/regressions/<name>/: what the fuzzers found, each fixed), so a finding stays fixed
# without clang.
if(BUILD_TESTING AND NOT NUTATE_FUZZ)
  set(NT_FUZZ_REPLAY_scenario "${CMAKE_SOURCE_DIR}/examples")
  set(NT_FUZZ_REPLAY_png "${CMAKE_SOURCE_DIR}/tests/golden/direct.png" "${CMAKE_SOURCE_DIR}/fuzz/seeds/png")
  set(NT_FUZZ_REPLAY_video "${CMAKE_SOURCE_DIR}/fuzz/seeds/video")
  set(NT_FUZZ_REPLAY_cli "${CMAKE_SOURCE_DIR}/fuzz/seeds/cli")
  foreach(name scenario png video cli)
    if(IS_DIRECTORY "${CMAKE_SOURCE_DIR}/fuzz/regressions/${name}")
      list(APPEND NT_FUZZ_REPLAY_${name} "${CMAKE_SOURCE_DIR}/fuzz/regressions/${name}")
    endif()
  endforeach()
  foreach(name scenario png video cli)
    add_executable(test_fuzz_replay_${name} "${CMAKE_SOURCE_DIR}/fuzz/fuzz_${name}.c"
                   "${CMAKE_SOURCE_DIR}/fuzz/replay_main.c")
    target_compile_options(test_fuzz_replay_${name} PRIVATE ${NT_WARNINGS})
    target_link_libraries(test_fuzz_replay_${name} PRIVATE nutate_lib)
    target_include_directories(test_fuzz_replay_${name} PRIVATE "${CMAKE_SOURCE_DIR}/src") # core's private helpers
    add_test(NAME test_fuzz_replay_${name} COMMAND test_fuzz_replay_${name} ${NT_FUZZ_REPLAY_${name}})
  endforeach()
  target_compile_definitions(test_fuzz_replay_cli PRIVATE NT_FUZZ_NUTATE="$<TARGET_FILE:nutate>"
                             NT_FUZZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(test_fuzz_replay_cli nutate)
endif()
