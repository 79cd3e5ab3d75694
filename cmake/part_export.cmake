# The export module's build parts (docs/export.md): the HTML viewer's files embedded in the
# library — assets/viewer/ (ours) and three.js with the add-ons the viewer imports, read from
# node_modules/ (package.json pins them; scripts/bootstrap runs `npm ci`). Without
# node_modules/three the library builds all the same and `export -o X.html` says why it cannot.
set(NT_THREE_DIR "${CMAKE_SOURCE_DIR}/node_modules/three")
file(GLOB NT_VIEWER_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/assets/viewer/*.html"
     "${CMAKE_SOURCE_DIR}/assets/viewer/*.js")
set(NT_THREE_FILES
    "${NT_THREE_DIR}/build/three.module.min.js"
    "${NT_THREE_DIR}/examples/jsm/loaders/GLTFLoader.js"
    "${NT_THREE_DIR}/examples/jsm/controls/OrbitControls.js"
    "${NT_THREE_DIR}/examples/jsm/utils/BufferGeometryUtils.js")
set(NT_HAVE_THREE ON)
foreach(f IN LISTS NT_THREE_FILES)
  if(NOT EXISTS "${f}")
    set(NT_HAVE_THREE OFF)
  endif()
endforeach()
if(NT_HAVE_THREE)
  list(APPEND NT_VIEWER_FILES ${NT_THREE_FILES})
else()
  message(STATUS "nutate: no node_modules/three (run `npm ci`): the HTML viewer is left out")
endif()
nt_embed("${NT_GEN}/viewer.c" nt_embedded_viewer ${NT_VIEWER_FILES})
target_sources(nutate_lib PRIVATE "${NT_GEN}/viewer.c")

if(BUILD_TESTING)
  # The validator and the browser test need node and the pinned packages; without them the
  # tests report themselves skipped (exit 77).
  foreach(t test_export_validator test_export_browser)
    if(TEST ${t})
      set_tests_properties(${t} PROPERTIES LABELS integration SKIP_RETURN_CODE 77)
    endif()
  endforeach()
endif()
