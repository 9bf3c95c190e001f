# sim/: the DEM engine. Depends on the standard library, OpenMP and Eigen only.
add_library(silo_sim STATIC
  engine.cpp
  engine_state.cpp
  init_particles.cpp
  neighbor_list.cpp
  particles.cpp
  checkpoint_io.cpp
  protocol.cpp
  validate.cpp
  time_step.cpp
)
target_include_directories(silo_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(silo_sim PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
