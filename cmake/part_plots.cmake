# The "view + plots" layout and the captions (src/plot/plot_video.c): a golden still of a preset
# with its panels and a caption on, and the GIF-defaults test (a whole default animation: slow).
if(BUILD_TESTING)
  set(NUTATE_EXECUTABLE "$<TARGET_FILE:nutate>")
  include("${CMAKE_SOURCE_DIR}/cmake/NutateImageTest.cmake")
  # dzhanibekov at 640 x 360, 9.2 s: its omega panel part drawn, the second flip's caption on.
  nutate_add_image_test(NAME golden_plots_dzhanibekov SCENARIO dzhanibekov TIME 9.2 WIDTH 640 HEIGHT 360
                        BASELINE "${CMAKE_SOURCE_DIR}/tests/golden/plots/dzhanibekov.png" LABELS golden)
  nutate_add_image_test(NAME golden_plots_dzhanibekov_threads1 SCENARIO dzhanibekov TIME 9.2 WIDTH 640 HEIGHT 360
                        BASELINE "${CMAKE_SOURCE_DIR}/tests/golden/plots/dzhanibekov.png" LABELS golden NO_UPDATE
                        ENVIRONMENT LP_NUM_THREADS=1)
  if(TEST test_render_gif_defaults)
    set_tests_properties(test_render_gif_defaults PROPERTIES LABELS slow)
  endif()
endif()
