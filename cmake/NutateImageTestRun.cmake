# NutateImageTestRun — the body of one nutate_add_image_test (run by ctest as cmake -P).
# Inputs: NUTATE SCENARIO TIME BASELINE OUTPUT DIFF STILL_ARGS COMPARE_ARGS ('|'-joined) UPDATE
# NO_UPDATE.
string(REPLACE "|" ";" still_args "${STILL_ARGS}")
string(REPLACE "|" ";" compare_args "${COMPARE_ARGS}")
get_filename_component(outdir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${outdir}")
file(REMOVE "${OUTPUT}" "${DIFF}")

execute_process(COMMAND "${NUTATE}" still "${SCENARIO}" -t "${TIME}" -o "${OUTPUT}" ${still_args}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nutate still ${SCENARIO} -t ${TIME} failed (${rc}): ${err}")
endif()

if(NOT NO_UPDATE AND (UPDATE OR "$ENV{NUTATE_UPDATE_BASELINES}" MATCHES "^(1|ON|on|yes|YES|true|TRUE)$"))
  get_filename_component(bdir "${BASELINE}" DIRECTORY)
  file(MAKE_DIRECTORY "${bdir}")
  file(COPY_FILE "${OUTPUT}" "${BASELINE}")
  message(STATUS "baseline updated: ${BASELINE}")
  return()
endif()
if(NOT EXISTS "${BASELINE}")
  message(FATAL_ERROR "no baseline ${BASELINE}: render it with NUTATE_UPDATE_BASELINES=1 ctest -R <test>, "
                      "review it, and commit it (the render is at ${OUTPUT})")
endif()

execute_process(COMMAND "${NUTATE}" compare "${BASELINE}" "${OUTPUT}" --diff "${DIFF}" ${compare_args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc EQUAL 0)
  file(REMOVE "${DIFF}")
elseif(rc EQUAL 1)
  message(FATAL_ERROR "${OUTPUT} differs from ${BASELINE} beyond the thresholds; difference image: ${DIFF}\n"
                      "If the change is intended: NUTATE_UPDATE_BASELINES=1 ctest -R <test>")
else()
  message(FATAL_ERROR "nutate compare failed (${rc})")
endif()
