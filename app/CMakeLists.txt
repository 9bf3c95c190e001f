# app/: the silo executable (CLI, scene files, threads, store, GUI).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# VTK's XML writers for the files ParaView and VisIt open (app/vtk_files.h; the VTK render/ links).
find_package(VTK 9.1 REQUIRED COMPONENTS IOXML)

add_subdirectory(pipeline)
add_subdirectory(store)
add_subdirectory(gui)

# The built-in scenes, compiled in: assets/scenes/default.toml (the default, and what a scene file
# inherits unless it names a base) and assets/scenes/paper.toml (base = "paper").
file(READ ${PROJECT_SOURCE_DIR}/assets/scenes/default.toml SILO_DEFAULT_SCENE)
file(READ ${PROJECT_SOURCE_DIR}/assets/scenes/paper.toml SILO_PAPER_SCENE)
configure_file(builtin_scenes.inc.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.inc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/scenes/default.toml
             ${PROJECT_SOURCE_DIR}/assets/scenes/paper.toml)

# The version and the git commit, refreshed at every build (cmake/version.cmake): app/version.cpp.
add_custom_target(silo_version_inc
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/version.inc
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version.inc
  COMMENT "silo version and commit")

add_library(silo_app STATIC
  version.cpp
  sweep/cmd_sweep.cpp
  sweep/sweep_spec.cpp
  sweep/sweep_table.cpp
  sweep/sweep_fits.cpp
  sweep/sweep_figures.cpp
  accuracy/accuracy_drain.cpp
  accuracy/accuracy_metrics.cpp
  accuracy/accuracy_plot.cpp
  accuracy/accuracy_report.cpp
  accuracy/accuracy_rungs.cpp
  accuracy/cmd_accuracy.cpp
  cmd_bench.cpp
  data_dir.cpp
  cmd_run.cpp
  cmd_analyze.cpp
  cmd_gui.cpp
  cmd_render.cpp
  lammps_dump.cpp
  lammps_export.cpp
  memory_budget.cpp
  output_dir.cpp
  packing_cache.cpp
  progress.cpp
  settle_eta.cpp
  render_output.cpp
  replicas.cpp
  run/consumer_thread.cpp
  run/drain_schedule.cpp
  run/in_situ_run.cpp
  run/thread_tuner.cpp
  spacetime_history.cpp
  store_output.cpp
  run_consumer.cpp
  scene_file.cpp
  scene_keys.cpp
  sinks.cpp
  summary.cpp
  vtk_files.cpp
  vtk_output.cpp
  thinned_record.cpp
)
target_include_directories(silo_app PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(silo_app PUBLIC silo_sim silo_analysis silo_render silo_pipeline silo_store silo_gui
  CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::TOMLPP Threads::Threads VTK::IOXML)

add_executable(silo main.cpp)
target_link_libraries(silo PRIVATE silo_app)
add_dependencies(silo_app silo_version_inc)
