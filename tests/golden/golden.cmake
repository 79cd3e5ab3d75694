# nutate's own golden-image tests, through the same nutate_add_image_test() users get (included
# by cmake/part_compare.cmake). For every preset with a baseline tests/golden/PRESET.png:
#   golden_PRESET          a 320x180 still at t = 2 s (rw-*: 0.2 s) against the baseline, default tolerances
#   golden_PRESET_sse41    the same with llvmpipe restricted to SSE4.1 (GALLIUM_OVERRIDE_CPU_CAPS)
#   golden_PRESET_threads1 the same with one llvmpipe rasteriser thread (LP_NUM_THREADS=1)
# The default tolerances must pass all three (docs/compare.md). After an intended change to the
# look of the frames: NUTATE_UPDATE_BASELINES=1 ctest -R '^golden_[a-z0-9-]*$', review, commit.
# test_compare_golden_presets.sh checks that every preset has a baseline.
set(NT_GOLDEN_TIME 2)
# nt_golden_time(PRESET OUT): the time (s) of PRESET's golden still, the one rule for every
# golden test (cmake/part_egl.cmake's too). The reaction-wheel presets (rw-*) run 0.3 s at
# 1/100 speed: their stills are at t = 0.2 s.
function(nt_golden_time preset out)
  if(preset MATCHES "^rw-")
    set(${out} 0.2 PARENT_SCOPE)
  else()
    set(${out} ${NT_GOLDEN_TIME} PARENT_SCOPE)
  endif()
endfunction()
file(GLOB NT_GOLDEN_PRESETS CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/examples/*.ini")
foreach(ini IN LISTS NT_GOLDEN_PRESETS)
  get_filename_component(preset "${ini}" NAME_WE)
  set(baseline "${CMAKE_SOURCE_DIR}/tests/golden/${preset}.png")
  nt_golden_time(${preset} time)
  nutate_add_image_test(NAME golden_${preset} SCENARIO ${preset} TIME ${time}
                        BASELINE "${baseline}" LABELS golden)
  if(EXISTS "${baseline}")
    nutate_add_image_test(NAME golden_${preset}_sse41 SCENARIO ${preset} TIME ${time}
                          BASELINE "${baseline}" LABELS golden NO_UPDATE ENVIRONMENT GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)
    nutate_add_image_test(NAME golden_${preset}_threads1 SCENARIO ${preset} TIME ${time}
                          BASELINE "${baseline}" LABELS golden NO_UPDATE ENVIRONMENT LP_NUM_THREADS=1)
  endif()
endforeach()

# The light theme (view.theme = light: white page, print-safe colours) of the default animation
# and of one single-body preset, the same three ways; the baselines are tests/golden/light/.
# Named golden_light-PRESET so that the update command above regenerates them too.
foreach(preset IN ITEMS direct-vs-retrograde dzhanibekov)
  set(baseline "${CMAKE_SOURCE_DIR}/tests/golden/light/${preset}.png")
  nutate_add_image_test(NAME golden_light-${preset} SCENARIO ${preset} TIME ${NT_GOLDEN_TIME}
                        BASELINE "${baseline}" SET view.theme=light LABELS golden)
  if(EXISTS "${baseline}")
    nutate_add_image_test(NAME golden_light-${preset}_sse41 SCENARIO ${preset} TIME ${NT_GOLDEN_TIME}
                          BASELINE "${baseline}" SET view.theme=light LABELS golden NO_UPDATE
                          ENVIRONMENT GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)
    nutate_add_image_test(NAME golden_light-${preset}_threads1 SCENARIO ${preset} TIME ${NT_GOLDEN_TIME}
                          BASELINE "${baseline}" SET view.theme=light LABELS golden NO_UPDATE
                          ENVIRONMENT LP_NUM_THREADS=1)
  endif()
endforeach()
