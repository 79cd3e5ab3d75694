# sim: bench_sim finds bench/scipy_torque_free.py through the source directory.
if(TARGET bench_sim)
  target_compile_definitions(bench_sim PRIVATE NUTATE_BENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
