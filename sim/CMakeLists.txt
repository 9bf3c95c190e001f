# sim/: the DEM engine. Depends on the standard library, OpenMP and Eigen only.
add_library(silo_sim STATIC
  engine.cpp
  engine_state.cpp
  integrate.cpp
  pair_forces.cpp
  kinematics.cpp
  wall_forces.cpp
  init_particles.cpp
  neighbor_list.cpp
  particles.cpp
  checkpoint_io.cpp
  checkpoint_check.cpp
  protocol.cpp
  validate.cpp
  time_step.cpp
  walls/wall_list.cpp
  walls/plane_wall.cpp
  walls/floor_wall.cpp
  walls/segment_wall.cpp
)
target_include_directories(silo_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(silo_sim PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)

# The kernels are written to vectorise (docs/engine.md, "Speed"): sqrt without errno, FP ops
# that may be speculated (selects instead of branches), and no fused multiply-add contraction,
# so that the vector and the scalar code paths give the same bits (the determinism tests compare
# hashes across thread counts). With SILO_SIMD (default on) the engine alone is compiled for the
# build machine's vector units (-march=native: AVX-512 here, AVX2 or SSE elsewhere); the binary
# is meant to run where it was built, as CI and the README's commands do. -mtune=generic: with the
# build machine's own tuning (znver4) GCC uses the hardware gather instructions for the pair loop's
# indexed loads, which are slow there; generic tuning loads the elements one by one and was 10 %
# faster overall (docs/engine.md). Tuning changes no result.
option(SILO_SIMD "Compile the engine for the build machine's vector units (-march=native)" ON)
target_compile_options(silo_sim PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
if(SILO_SIMD AND NOT SILO_NATIVE)
  target_compile_options(silo_sim PRIVATE -march=native -mtune=generic)
endif()
