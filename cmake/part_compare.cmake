# The compare module's build parts: install rules for the nutate command and its CMake package
# (find_package(nutate) -> nutate::nutate and nutate_add_image_test), and nutate's own golden
# image tests (tests/golden/golden.cmake), which use the same function.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_executable(nutate::nutate ALIAS nutate)
install(TARGETS nutate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(NUTATE_INSTALL_BINDIR ${CMAKE_INSTALL_BINDIR})
set(NUTATE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/nutate)
configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/nutateConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/cmake/nutateConfig.cmake"
  INSTALL_DESTINATION ${NUTATE_INSTALL_CMAKEDIR}
  PATH_VARS NUTATE_INSTALL_BINDIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/cmake/nutateConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/cmake/nutateConfig.cmake"
              "${CMAKE_BINARY_DIR}/cmake/nutateConfigVersion.cmake"
              "${CMAKE_SOURCE_DIR}/cmake/NutateImageTest.cmake"
              "${CMAKE_SOURCE_DIR}/cmake/NutateImageTestRun.cmake"
        DESTINATION ${NUTATE_INSTALL_CMAKEDIR})

if(BUILD_TESTING)
  set(NUTATE_EXECUTABLE "$<TARGET_FILE:nutate>")
  include("${CMAKE_SOURCE_DIR}/cmake/NutateImageTest.cmake")
  if(EXISTS "${CMAKE_SOURCE_DIR}/tests/golden/golden.cmake")
    include("${CMAKE_SOURCE_DIR}/tests/golden/golden.cmake")
  endif()
endif()
