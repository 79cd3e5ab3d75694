# A project that uses an installed nutate through find_package (tests/test_install.sh builds it
# with CMAKE_PREFIX_PATH set to the install): the shipped C API example, linked once against
# the shared library (nutate::nutate) and once against the static one (nutate::static), and
# the path of the installed command (nutate::cli) written to cli_path.txt.
cmake_minimum_required(VERSION 3.22...3.25)
project(nutate_install_consumer LANGUAGES C)
set(CMAKE_C_STANDARD 17)
find_package(nutate 0.1 REQUIRED)
add_executable(consumer_shared "${NT_CONSUMER_SOURCE}")
target_link_libraries(consumer_shared PRIVATE nutate::nutate m)
add_executable(consumer_static "${NT_CONSUMER_SOURCE}")
target_link_libraries(consumer_static PRIVATE nutate::static)
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/cli_path.txt" CONTENT "$<TARGET_FILE:nutate::cli>")
