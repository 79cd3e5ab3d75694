# A project that uses an installed nutate through find_package (tests/test_install.sh builds it
# with CMAKE_PREFIX_PATH set to the install): each shipped C API example (NT_CONSUMER_SOURCES),
# linked once against the shared library (nutate::nutate) and once against the static one
# (nutate::static) with exactly the README's line and nothing else, and the path of the
# installed command (nutate::cli) written to cli_path.txt.
cmake_minimum_required(VERSION 3.22...3.25)
project(nutate_install_consumer LANGUAGES C)
set(CMAKE_C_STANDARD 17)
find_package(nutate 0.1 REQUIRED)
foreach(src IN LISTS NT_CONSUMER_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name}_shared "${src}")
  target_link_libraries(${name}_shared PRIVATE nutate::nutate)
  add_executable(${name}_static "${src}")
  target_link_libraries(${name}_static PRIVATE nutate::static)
endforeach()
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/cli_path.txt" CONTENT "$<TARGET_FILE:nutate::cli>")
