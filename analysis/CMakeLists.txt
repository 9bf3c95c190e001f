# silo_analysis: in-situ measurements (spacetime diagrams, wave tracker, discharge, packing, fits).
# Depends on sim/ headers only (no compiled sim code), Eigen (linear algebra, FFT) and nlohmann-json.
find_package(nlohmann_json 3 REQUIRED)

add_library(silo_analysis STATIC
  anomaly.cpp
  baseline.cpp
  derived.cpp
  discharge.cpp
  fits.cpp
  first_arrival.cpp
  flow_mask.cpp
  front_statistics.cpp
  global_field.cpp
  json.cpp
  run_wave_config.cpp
  lag_correlation.cpp
  packing.cpp
  peak.cpp
  ridges.cpp
  slant_stack.cpp
  spacetime.cpp
  track_linker.cpp
  wave_beam.cpp
  wave_tracker.cpp
  welch_spectrum.cpp
)
# `#include "analysis/…"` and `#include "sim/…"` from the project root.
target_include_directories(silo_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(silo_analysis PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(silo_analysis PUBLIC cxx_std_20)
