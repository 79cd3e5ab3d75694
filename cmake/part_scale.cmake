# The scale-out tests (docs/scale-out.md): the Slurm one starts munged, slurmctld and slurmd, so it
# is an integration test (run once; .ci/run leaves it out of the EGL and sanitizer re-runs).
if(BUILD_TESTING AND TEST test_slurm)
  set_tests_properties(test_slurm PROPERTIES LABELS "integration" TIMEOUT 300)
endif()
