// What a Checkpoint must satisfy before the engine indexes anything with it (issue 15): it comes from
// files (the settled-packing cache, run.h5's checkpoint for --resume) that may be damaged or tampered
// with, and a bad size, tag or pair reference would otherwise read or write out of bounds.
#pragma once
#include <string>

#include "sim/checkpoint.h"
#include "sim/config.h"

namespace silo::sim {

// "" if cp is consistent with itself and with the scene cfg; otherwise the first problem, naming the
// field and the particle or pair:
//  - every per-particle array holds one value per particle, the wall histories 3 per named wall
//    (each a wall of the scene),
//    the pair arrays one row (3 history values) per pair, the exits a time per tag;
//  - tags strictly increasing, in [0, particles.count), no tag both in the silo and among the exits;
//  - each pair's tags are particles in the silo, the first below the second;
//  - every number finite, step ≥ 0, time ≥ 0, radii positive;
//  - centres inside the silo's box, widened by one diameter (x, z), and within ten heights in y.
std::string checkpoint_problem(const Checkpoint& cp, const SimConfig& cfg);

}  // namespace silo::sim
