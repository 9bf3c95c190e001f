// JSON views of the analysis results, with SI units in the key names (`speed_m_per_s`).
// A Measured quantity named q in unit u becomes four keys: q_u (null when unresolved), q_err_u,
// q_resolved and, when unresolved, q_unresolved_reason. NaN is written as null.
#pragma once
#include <nlohmann/json.hpp>

#include "analysis/derived.h"
#include "analysis/discharge.h"
#include "analysis/fits.h"
#include "analysis/packing.h"
#include "analysis/wave_report.h"

namespace silo::analysis {

// Adds the four keys of a Measured quantity `name` in `unit` to j.
void put_measured(nlohmann::json& j, const std::string& name, const std::string& unit, const Measured& m);
// A front (trajectory included when with_trajectory).
nlohmann::json to_json(const Front& f, bool with_trajectory = false);
// The whole wave report (fronts without trajectories unless asked).
nlohmann::json to_json(const WaveReport& r, bool with_trajectories = false);
// The discharge rate fit.
nlohmann::json to_json(const RateFit& f);
// A power-law fit.
nlohmann::json to_json(const PowerLawFit& f);
// A Beverloo fit.
nlohmann::json to_json(const BeverlooFit& f);
// One region's packing numbers.
nlohmann::json to_json(const RegionStats& r);
// The packing numbers of a snapshot.
nlohmann::json to_json(const PackingStats& p);
// Γ, c0, v_G.
nlohmann::json to_json(const Derived& d);

}  // namespace silo::analysis
