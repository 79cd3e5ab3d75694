# The compare module's build parts: nutate's own golden image tests (tests/golden/golden.cmake),
# through nutate_add_image_test, the function find_package(nutate) gives users
# (the install rules are in cmake/part_install.cmake).
if(BUILD_TESTING)
  set(NUTATE_EXECUTABLE "$<TARGET_FILE:nutate>")
  include("${CMAKE_SOURCE_DIR}/cmake/NutateImageTest.cmake")
  if(EXISTS "${CMAKE_SOURCE_DIR}/tests/golden/golden.cmake")
    include("${CMAKE_SOURCE_DIR}/tests/golden/golden.cmake")
  endif()
endif()
if(BUILD_TESTING AND TEST test_compare_report_browser)
  # A browser: run once (.ci/run leaves integration tests out of its re-runs); 77 = not installed.
  set_tests_properties(test_compare_report_browser PROPERTIES LABELS integration SKIP_RETURN_CODE 77)
endif()
