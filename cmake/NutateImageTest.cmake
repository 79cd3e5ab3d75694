# NutateImageTest — golden-image tests with nutate, for CTest.
#
#   find_package(nutate REQUIRED)          # or include() this file with NUTATE_EXECUTABLE set
#   nutate_add_image_test(NAME attitude_t5
#       SCENARIO scenarios/mission.ini     # a file or a preset name
#       TIME 5                             # s of simulated time
#       BASELINE ${CMAKE_CURRENT_SOURCE_DIR}/golden/attitude_t5.png
#       [WIDTH 320] [HEIGHT 180]           # px (defaults 320 x 180)
#       [MAX_RMSE 0.25] [MIN_SSIM 0.9999]     # thresholds; the documented defaults when none given
#       [MIN_PSNR dB] [MAX_DIFF n] [MAX_BAD_PIXELS n|p%] [ANTIALIAS]
#       [SET section.key=value ...]        # --set overrides for the render
#       [NO_UPDATE]                        # never rewrites BASELINE (variants of another test)
#       [STILL_ARGS ...] [COMPARE_ARGS ...] [LABELS ...] [ENVIRONMENT VAR=value ...])
#
# The test renders `nutate still` into ${CMAKE_CURRENT_BINARY_DIR}/nutate-image-tests/NAME.png
# and compares it with BASELINE by `nutate compare`. On failure the difference image is left
# beside it as NAME-diff.png (and the report is in the test's output). With the environment
# variable NUTATE_UPDATE_BASELINES=1 at test time (or -DNUTATE_UPDATE_BASELINES=ON at configure
# time), the test copies its render over BASELINE instead, and passes: `NUTATE_UPDATE_BASELINES=1
# ctest -R NAME`, then review and commit the new PNGs. A missing baseline fails with that hint.
#
# Defaults (docs/compare.md gives the evidence): MAX_RMSE 0.25 and MIN_SSIM 0.9999 — they pass across
# llvmpipe's CPU paths and thread counts, and fail for a body rotated by 1 degree, a missing
# arrow, or a label with one wrong digit.
include_guard(GLOBAL)

# Not cache entries: a newer nutate's defaults must reach existing build trees. Set them (-D or
# before find_package) to change them for a whole project.
if(NOT DEFINED NUTATE_IMAGE_TEST_DEFAULT_MAX_RMSE)
  set(NUTATE_IMAGE_TEST_DEFAULT_MAX_RMSE 0.25)
endif()
if(NOT DEFINED NUTATE_IMAGE_TEST_DEFAULT_MIN_SSIM)
  set(NUTATE_IMAGE_TEST_DEFAULT_MIN_SSIM 0.9999)
endif()
option(NUTATE_UPDATE_BASELINES "nutate_add_image_test: rewrite baselines instead of comparing" OFF)
set(_NUTATE_IMAGE_TEST_RUNNER "${CMAKE_CURRENT_LIST_DIR}/NutateImageTestRun.cmake")

function(nutate_add_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 A "ANTIALIAS;NO_UPDATE"
    "NAME;SCENARIO;TIME;BASELINE;WIDTH;HEIGHT;MAX_RMSE;MIN_SSIM;MIN_PSNR;MAX_DIFF;MAX_BAD_PIXELS"
    "SET;STILL_ARGS;COMPARE_ARGS;LABELS;ENVIRONMENT")
  foreach(req NAME SCENARIO BASELINE)
    if(NOT DEFINED A_${req})
      message(FATAL_ERROR "nutate_add_image_test: ${req} is required")
    endif()
  endforeach()
  if(A_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "nutate_add_image_test(${A_NAME}): unknown arguments ${A_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT DEFINED A_TIME)
    set(A_TIME 0)
  endif()
  if(NOT DEFINED A_WIDTH)
    set(A_WIDTH 320)
  endif()
  if(NOT DEFINED A_HEIGHT)
    set(A_HEIGHT 180)
  endif()
  if(TARGET nutate::cli)
    set(exe "$<TARGET_FILE:nutate::cli>")
  elseif(NUTATE_EXECUTABLE)
    set(exe "${NUTATE_EXECUTABLE}")
  else()
    find_program(NUTATE_EXECUTABLE nutate REQUIRED)
    set(exe "${NUTATE_EXECUTABLE}")
  endif()
  get_filename_component(baseline "${A_BASELINE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

  set(cmp ${A_COMPARE_ARGS})
  if(NOT DEFINED A_MAX_RMSE AND NOT DEFINED A_MIN_SSIM AND NOT DEFINED A_MIN_PSNR
     AND NOT DEFINED A_MAX_DIFF AND NOT DEFINED A_MAX_BAD_PIXELS)
    set(A_MAX_RMSE ${NUTATE_IMAGE_TEST_DEFAULT_MAX_RMSE})
    set(A_MIN_SSIM ${NUTATE_IMAGE_TEST_DEFAULT_MIN_SSIM})
  endif()
  foreach(pair "MAX_RMSE;--max-rmse" "MIN_SSIM;--min-ssim" "MIN_PSNR;--min-psnr"
               "MAX_DIFF;--max-diff" "MAX_BAD_PIXELS;--max-bad-pixels")
    list(GET pair 0 key)
    list(GET pair 1 flag)
    if(DEFINED A_${key})
      list(APPEND cmp ${flag} ${A_${key}})
    endif()
  endforeach()
  if(A_ANTIALIAS)
    list(APPEND cmp --antialias)
  endif()
  set(still --width ${A_WIDTH} --height ${A_HEIGHT} --quiet ${A_STILL_ARGS})
  foreach(s IN LISTS A_SET)
    list(APPEND still --set "${s}")
  endforeach()
  # Lists cross the add_test command line joined by '|' (a ';' would split the argument).
  string(REPLACE ";" "|" still "${still}")
  string(REPLACE ";" "|" cmp "${cmp}")
  set(outdir "${CMAKE_CURRENT_BINARY_DIR}/nutate-image-tests")
  add_test(NAME ${A_NAME}
    COMMAND ${CMAKE_COMMAND}
      "-DNUTATE=${exe}" "-DSCENARIO=${A_SCENARIO}" "-DTIME=${A_TIME}" "-DBASELINE=${baseline}"
      "-DOUTPUT=${outdir}/${A_NAME}.png" "-DDIFF=${outdir}/${A_NAME}-diff.png"
      "-DSTILL_ARGS=${still}" "-DCOMPARE_ARGS=${cmp}" "-DUPDATE=${NUTATE_UPDATE_BASELINES}" "-DNO_UPDATE=${A_NO_UPDATE}"
      -P "${_NUTATE_IMAGE_TEST_RUNNER}")
  set_property(TEST ${A_NAME} APPEND PROPERTY LABELS nutate-image ${A_LABELS})
  if(A_ENVIRONMENT)
    set_property(TEST ${A_NAME} APPEND PROPERTY ENVIRONMENT ${A_ENVIRONMENT})
  endif()
endfunction()
