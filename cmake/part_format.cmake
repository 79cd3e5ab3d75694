# The number writer's longer proof (tests/test_format.c): 20 000 000 random doubles, every 100th
# against printf's references (the default run: 10 000 000, every 250th). Labelled slow.
if(BUILD_TESTING)
  add_test(NAME test_format_full COMMAND test_format 20000000 100 WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(test_format_full PROPERTIES LABELS slow)
endif()
