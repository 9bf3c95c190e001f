// The sweep's table: one row per point and replica, read from the runs' summary.json, and the
// per-point means with the replica spread; written as sweep.json and sweep.csv.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "app/sweep/sweep_spec.h"

namespace silo::app {

// The columns of sweep.csv, in order (every row of sweep.json holds the same keys).
const std::vector<std::string>& sweep_columns();

// One row: the point's axis values, the replica and its seed, and the headline numbers of its summary
// (discharge, flow-wave c, f, λ with errors and resolved flags, φ, Z, max δ/R, inertial numbers, Γ, c0,
// v_G, the time step used, the state hash, status).
nlohmann::json sweep_row(const SweepPoint& point, int replica, std::uint64_t seed, const std::string& dir,
                         const nlohmann::json& summary);

// Per point: for each numeric column, the mean and the sample spread over the replicas that have it.
nlohmann::json point_means(const std::vector<nlohmann::json>& rows);

// sweep.csv text (header + rows; empty cells for missing values).
std::string sweep_csv(const std::vector<nlohmann::json>& rows);

}  // namespace silo::app
