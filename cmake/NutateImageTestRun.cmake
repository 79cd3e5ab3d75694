# NutateImageTestRun — the body of one nutate_add_image_test (run by ctest as cmake -P).
# Inputs: NUTATE; SCENARIO and TIME (nutate renders OUTPUT) or RENDER_COMMAND (runs, must write
# OUTPUT; empty: OUTPUT is made by someone else); BASELINES; DIFF; REPORT; STILL_ARGS,
# COMPARE_ARGS, RENDER_COMMAND, BASELINES '|'-joined; UPDATE; NO_UPDATE.
cmake_policy(VERSION 3.22...3.25) # IN_LIST, and the rest of this era's behaviour
foreach(v STILL_ARGS COMPARE_ARGS RENDER_COMMAND BASELINES)
  string(REPLACE "|" ";" ${v} "${${v}}")
endforeach()
get_filename_component(outdir "${DIFF}" DIRECTORY)
file(MAKE_DIRECTORY "${outdir}")
file(REMOVE "${DIFF}")
file(REMOVE_RECURSE "${REPORT}")

if(SCENARIO)
  file(REMOVE "${OUTPUT}")
  execute_process(COMMAND "${NUTATE}" still "${SCENARIO}" -t "${TIME}" -o "${OUTPUT}" ${STILL_ARGS}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nutate still ${SCENARIO} -t ${TIME} failed (${rc}): ${err}")
  endif()
elseif(RENDER_COMMAND)
  file(REMOVE "${OUTPUT}") # a stale file from an earlier run must not pass for this one
  get_filename_component(imgdir "${OUTPUT}" DIRECTORY)
  file(MAKE_DIRECTORY "${imgdir}")
  execute_process(COMMAND ${RENDER_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "COMMAND ${RENDER_COMMAND} failed (${rc}):\n${out}${err}")
  endif()
endif()
if(NOT EXISTS "${OUTPUT}")
  message(FATAL_ERROR "${OUTPUT} does not exist: the COMMAND (or the step before the test) must write it")
endif()

list(GET BASELINES 0 first)
if(NOT NO_UPDATE AND (UPDATE OR "$ENV{NUTATE_UPDATE_BASELINES}" MATCHES "^(1|ON|on|yes|YES|true|TRUE)$"))
  get_filename_component(bdir "${first}" DIRECTORY)
  file(MAKE_DIRECTORY "${bdir}")
  file(COPY_FILE "${OUTPUT}" "${first}")
  message(STATUS "baseline updated: ${first}")
  return()
endif()
if(NOT EXISTS "${first}")
  message(FATAL_ERROR "no baseline ${first}: write it with NUTATE_UPDATE_BASELINES=1 ctest -R <test>, "
                      "review it, and commit it (the file is at ${OUTPUT})")
endif()

# The alternates: every other BASELINE given, then NAME_N.EXT beside the first, by N.
set(alternates "")
set(given ${BASELINES})
list(REMOVE_AT given 0)
foreach(b IN LISTS given)
  list(APPEND alternates --baseline "${b}")
endforeach()
get_filename_component(bdir "${first}" DIRECTORY)
get_filename_component(stem "${first}" NAME_WLE)
get_filename_component(ext "${first}" LAST_EXT)
file(GLOB found LIST_DIRECTORIES false "${bdir}/${stem}_[0-9]*${ext}")
list(SORT found COMPARE NATURAL)
foreach(b IN LISTS found)
  get_filename_component(n "${b}" NAME_WLE)
  if(n MATCHES "^${stem}_[0-9]+$" AND NOT b IN_LIST BASELINES)
    list(APPEND alternates --baseline "${b}")
  endif()
endforeach()

set(alternates_note "")
if(alternates)
  set(alternates_note " and its other baselines")
endif()
execute_process(COMMAND "${NUTATE}" compare "${first}" "${OUTPUT}" ${alternates} --diff "${DIFF}"
                        --report "${REPORT}" ${COMPARE_ARGS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc EQUAL 0)
  file(REMOVE "${DIFF}")
  file(REMOVE_RECURSE "${REPORT}")
elseif(rc EQUAL 1)
  message(FATAL_ERROR "${OUTPUT} differs from ${first}${alternates_note} beyond the thresholds\n"
                      "difference image: ${DIFF}\nreport: ${REPORT}/index.html\n"
                      "If the change is intended: NUTATE_UPDATE_BASELINES=1 ctest -R <test>")
else()
  message(FATAL_ERROR "nutate compare failed (${rc})")
endif()
