add_executable(sim_tests
  contact_model_test.cpp
  collision_test.cpp
  floor_test.cpp
  energy_test.cpp
  determinism_test.cpp
  checkpoint_check_test.cpp
  hard_cases_test.cpp
  validate_test.cpp
  run_checks_test.cpp
  fidelity_ladder_test.cpp
  kernels_test.cpp
  settle_test.cpp
  walls_test.cpp
)
target_link_libraries(sim_tests PRIVATE silo_sim GTest::gtest_main)
gtest_discover_tests(sim_tests PROPERTIES LABELS sim ENVIRONMENT "OMP_WAIT_POLICY=passive" DISCOVERY_TIMEOUT 60)
