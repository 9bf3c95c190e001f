# Tests of silo_analysis: synthetic fields with known answers (see each test's comments).
add_executable(silo_analysis_tests
  test_spacetime_sampler.cpp
  test_wave_tracker.cpp
  test_flow_mask.cpp
  test_run_wave_config.cpp
  test_wave_beam.cpp
  test_estimator_scales.cpp
  test_fits.cpp
  test_packing.cpp
)
target_link_libraries(silo_analysis_tests PRIVATE silo_analysis GTest::gtest_main)
gtest_discover_tests(silo_analysis_tests PROPERTIES LABELS analysis)

# Timing of the sampler and the tracker (prints; not part of the suite).
add_executable(silo_analysis_bench bench_sampler.cpp)
target_link_libraries(silo_analysis_bench PRIVATE silo_analysis)
