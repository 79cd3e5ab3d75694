# NutateImageTest — golden-image tests with nutate, for CTest: nutate's own renders, or any
# program's PNGs and videos.
#
#   find_package(nutate REQUIRED)          # or include() this file with NUTATE_EXECUTABLE set
#
#   # A still that nutate renders:
#   nutate_add_image_test(NAME attitude_t5
#       SCENARIO scenarios/mission.ini     # a file or a preset name
#       TIME 5                             # s of simulated time
#       BASELINE ${CMAKE_CURRENT_SOURCE_DIR}/golden/attitude_t5.png
#       [WIDTH 320] [HEIGHT 180]           # px (defaults 320 x 180)
#       [SET section.key=value ...] [STILL_ARGS ...])   # --set overrides, more `still` options
#
#   # Any renderer's image or video:
#   nutate_add_image_test(NAME my_frame
#       IMAGE out/frame.png                # what is compared (relative: to the build directory);
#                                          # .png, or a video (.mp4 .webm .gif .mkv ...) compared
#                                          # frame by frame
#       BASELINE golden/frame.png [golden/frame_mesa.png ...]   # relative: to the source directory
#       [COMMAND my_renderer --out out/frame.png ...])  # runs first (in the build directory) and
#                                          # must write IMAGE; a target name as the first word
#                                          # runs that target's file. Give COMMAND last: every
#                                          # word after it is the command's.
#
#   Both forms take:
#       [MAX_RMSE 0.25] [MIN_SSIM 0.9999]  # thresholds; the documented defaults when none given
#       [MIN_PSNR dB] [MAX_DIFF n] [MAX_BAD_PIXELS n|p%] [ANTIALIAS]
#       [NO_UPDATE]                        # never rewrites BASELINE (variants of another test)
#       [COMPARE_ARGS ...] [LABELS ...] [ENVIRONMENT VAR=value ...]
#
# Several baselines (VTK's valid variants for platforms that legitimately differ): every BASELINE
# given, and NAME_1.EXT, NAME_2.EXT, ... found beside the first one (NAME.EXT) when the test runs.
# The test passes when IMAGE matches any of them; the report names the one that matched or the
# closest.
#
# The SCENARIO form renders `nutate still` into ${CMAKE_CURRENT_BINARY_DIR}/nutate-image-tests/
# NAME.png; both compare by `nutate compare`. On failure the difference image is left in
# nutate-image-tests/ as NAME-diff.png and the HTML report (expected | actual | diff, slider,
# zoom) as NAME-report/index.html, and the test's output names both. With the environment
# variable NUTATE_UPDATE_BASELINES=1 at test time (or -DNUTATE_UPDATE_BASELINES=ON at configure
# time), the test copies its render (or IMAGE) over the first BASELINE instead, and passes:
# `NUTATE_UPDATE_BASELINES=1 ctest -R NAME`, then review and commit the new files. A missing
# baseline fails with that hint.
#
# Defaults (docs/compare.md gives the evidence): MAX_RMSE 0.25 and MIN_SSIM 0.9999 — they pass across
# llvmpipe's CPU paths and thread counts, and fail for a body rotated by 1 degree, a missing
# arrow, or a label with one wrong digit. For another renderer's images, measure its own noise.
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
    "NAME;SCENARIO;IMAGE;TIME;WIDTH;HEIGHT;MAX_RMSE;MIN_SSIM;MIN_PSNR;MAX_DIFF;MAX_BAD_PIXELS"
    "BASELINE;SET;STILL_ARGS;COMPARE_ARGS;LABELS;ENVIRONMENT;COMMAND")
  foreach(req NAME BASELINE)
    if(NOT DEFINED A_${req})
      message(FATAL_ERROR "nutate_add_image_test: ${req} is required")
    endif()
  endforeach()
  if(A_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "nutate_add_image_test(${A_NAME}): unknown arguments ${A_UNPARSED_ARGUMENTS}")
  endif()
  if(DEFINED A_SCENARIO AND DEFINED A_IMAGE)
    message(FATAL_ERROR "nutate_add_image_test(${A_NAME}): SCENARIO or IMAGE, not both")
  elseif(NOT DEFINED A_SCENARIO AND NOT DEFINED A_IMAGE)
    message(FATAL_ERROR "nutate_add_image_test(${A_NAME}): SCENARIO (nutate renders it) or IMAGE (your file) is required")
  endif()
  if(DEFINED A_COMMAND AND NOT DEFINED A_IMAGE)
    message(FATAL_ERROR "nutate_add_image_test(${A_NAME}): COMMAND goes with IMAGE (the file it writes)")
  endif()
  if(DEFINED A_IMAGE)
    foreach(key TIME WIDTH HEIGHT SET STILL_ARGS)
      if(DEFINED A_${key})
        message(FATAL_ERROR "nutate_add_image_test(${A_NAME}): ${key} is for SCENARIO tests, not IMAGE")
      endif()
    endforeach()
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
  set(baselines "")
  foreach(b IN LISTS A_BASELINE)
    get_filename_component(b "${b}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND baselines "${b}")
  endforeach()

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
  set(outdir "${CMAKE_CURRENT_BINARY_DIR}/nutate-image-tests")
  set(still "")
  set(command "")
  if(DEFINED A_SCENARIO)
    set(image "${outdir}/${A_NAME}.png")
    set(still --width ${A_WIDTH} --height ${A_HEIGHT} --quiet ${A_STILL_ARGS})
    foreach(s IN LISTS A_SET)
      list(APPEND still --set "${s}")
    endforeach()
  else()
    get_filename_component(image "${A_IMAGE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    set(command ${A_COMMAND})
    if(command)
      list(GET command 0 first)
      if(TARGET "${first}")
        list(REMOVE_AT command 0)
        list(INSERT command 0 "$<TARGET_FILE:${first}>")
      endif()
    endif()
  endif()
  # Lists cross the add_test command line joined by '|' (a ';' would split the argument).
  foreach(v still cmp command baselines)
    string(REPLACE ";" "|" ${v} "${${v}}")
  endforeach()
  add_test(NAME ${A_NAME}
    COMMAND ${CMAKE_COMMAND}
      "-DNUTATE=${exe}" "-DSCENARIO=${A_SCENARIO}" "-DTIME=${A_TIME}" "-DBASELINES=${baselines}"
      "-DOUTPUT=${image}" "-DDIFF=${outdir}/${A_NAME}-diff.png" "-DREPORT=${outdir}/${A_NAME}-report"
      "-DRENDER_COMMAND=${command}" "-DSTILL_ARGS=${still}" "-DCOMPARE_ARGS=${cmp}"
      "-DUPDATE=${NUTATE_UPDATE_BASELINES}" "-DNO_UPDATE=${A_NO_UPDATE}"
      -P "${_NUTATE_IMAGE_TEST_RUNNER}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_property(TEST ${A_NAME} APPEND PROPERTY LABELS nutate-image ${A_LABELS})
  if(A_ENVIRONMENT)
    set_property(TEST ${A_NAME} APPEND PROPERTY ENVIRONMENT ${A_ENVIRONMENT})
  endif()
endfunction()
