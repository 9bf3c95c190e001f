// Snapshot: an immutable copy of the particle state at one instant, in tag order.
// It is the boundary between the engine and everything downstream (analysis, render, store):
// nothing downstream holds pointers into the engine.
#pragma once
#include <cstdint>
#include <vector>

namespace silo::sim {

struct Snapshot {
  double time_s = 0.0;           // simulated time
  std::int64_t step = 0;         // step count since the start of the run
  bool outlet_open = false;      // plug removed?
  std::int64_t discharged = 0;   // particles that have left through the outlet so far
  // Per particle, sorted by tag (only particles still in the silo).
  std::vector<std::int32_t> tag;
  std::vector<double> x, y, z;        // position, m
  std::vector<double> vx, vy, vz;     // velocity, m/s
  std::vector<double> radius;         // m
  // Contact state at the last force evaluation, per particle (same order).
  std::vector<std::int32_t> contacts;         // particle-particle contacts (delta > 0)
  std::vector<double> overlap_max_ratio;      // max delta/R over its particle and wall contacts
  // Sum over the particle's contacts (particles and walls) of arm * F_n, arm = distance from the
  // centre to the contact point, F_n the normal force (compression positive), N m. Summed over the
  // particles of a region of volume V this is the trace of the contact virial: P = sum / (3 V).
  std::vector<double> virial_trace_n_m;
};

}  // namespace silo::sim
