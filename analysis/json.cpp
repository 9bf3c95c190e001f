#include "analysis/json.h"

#include <cmath>

namespace silo::analysis {

namespace {
// NaN and infinities as null.
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

void put_measured(nlohmann::json& j, const std::string& name, const std::string& unit, const Measured& m) {
  const std::string u = unit.empty() ? "" : "_" + unit;
  j[name + u] = m.resolved ? num(m.value) : nlohmann::json(nullptr);
  j[name + "_err" + u] = m.resolved ? num(m.error) : nlohmann::json(nullptr);
  j[name + "_resolved"] = m.resolved;
  if (!m.resolved) j[name + "_unresolved_reason"] = m.reason;
}

nlohmann::json to_json(const Front& f, bool with_trajectory) {
  nlohmann::json j = {{"id", f.id},
                      {"polarity", f.polarity},
                      {"live", f.live},
                      {"birth_time_s", num(f.birth_time_s)},
                      {"birth_height_m", num(f.birth_height_m)},
                      {"death_time_s", num(f.death_time_s)},
                      {"death_height_m", num(f.death_height_m)},
                      {"speed_m_per_s", num(f.speed_m_per_s)},
                      {"speed_err_m_per_s", num(f.speed_err_m_per_s)},
                      {"n_points", f.n_points},
                      {"amplitude_m_per_s", num(f.amplitude_m_per_s)},
                      {"birth_amplitude_m_per_s", num(f.birth_amplitude_m_per_s)},
                      {"death_amplitude_m_per_s", num(f.death_amplitude_m_per_s)},
                      {"attenuation_length_m", num(f.attenuation_length_m)}};
  if (with_trajectory) {
    nlohmann::json t = nlohmann::json::array();
    for (const FrontPoint& p : f.trajectory) t.push_back({num(p.time_s), num(p.height_m), num(p.amplitude_m_per_s)});
    j["trajectory_time_s_height_m_amplitude_m_per_s"] = t;
  }
  return j;
}

nlohmann::json to_json(const WaveReport& r, bool with_trajectories) {
  nlohmann::json j;
  j["kind"] = r.kind;
  // What the errors cover (issue 11): the estimators within this record's one flow history. Other
  // packings of the same scene scatter more (docs/analysis.md, "Six packings at E = 1e5"); replicas
  // measure it.
  j["error_scope"] =
      "this run's estimators, within its one flow history; other packings of the scene scatter more (13 % in c on the paper "
      "scene at E = 1e5 over 6 packings, docs/analysis.md): silo run --replicas N reports the spread";
  j["region"] = r.kind == "flow" ? "inside the flowing column (the paper's waves)"
                                 : "the static packing above the flowing zone (the opening front and its traces)";
  j["n_columns"] = r.n_columns;
  j["sample_interval_s"] = num(r.sample_interval_s);
  j["bin_height_m"] = num(r.bin_height_m);
  j["max_trackable_speed_m_per_s"] = num(r.max_trackable_speed_m_per_s);
  j["n_fronts"] = r.n_fronts;
  j["n_fronts_positive"] = r.n_fronts_positive;
  j["n_fronts_negative"] = r.n_fronts_negative;
  j["dominant_polarity"] = r.dominant_polarity;
  put_measured(j, "speed", "m_per_s", r.speed_m_per_s);
  j["estimators_agree"] = r.estimators_agree;
  j["speed_over_c0"] = num(r.speed_over_c0);
  if (r.kind == "static_front") {
    put_measured(j, "first_arrival_speed", "m_per_s", r.first_arrival_speed_m_per_s);
    j["first_arrival_heights"] = r.first_arrival_heights;
  }
  put_measured(j, "slant_stack_speed", "m_per_s", r.slant_stack_speed_m_per_s);
  put_measured(j, "lag_speed", "m_per_s", r.lag_speed_m_per_s);
  put_measured(j, "front_speed", "m_per_s", r.front_speed_m_per_s);
  put_measured(j, "frequency", "hz", r.frequency_hz);
  put_measured(j, "passage_frequency", "hz", r.passage_frequency_hz);
  put_measured(j, "spectral_frequency", "hz", r.spectral_frequency_hz);
  if (r.kind == "flow") j["beam_reference_heights"] = r.beam_reference_heights;
  j["reference_height_m"] = num(r.reference_height_m);
  put_measured(j, "wavelength", "m", r.wavelength_m);
  put_measured(j, "spacing_wavelength", "m", r.spacing_wavelength_m);
  j["n_detections"] = r.n_detections;
  j["n_orphan_strong_detections"] = r.n_orphan_strong_detections;
  j["notes"] = r.notes;
  nlohmann::json fronts = nlohmann::json::array();
  for (const Front& f : r.fronts) fronts.push_back(to_json(f, with_trajectories));
  j["fronts"] = fronts;
  return j;
}

nlohmann::json to_json(const RateFit& f) {
  nlohmann::json j = {{"valid", f.valid},
                      {"rate_per_s", num(f.rate_per_s)},
                      {"rate_err_per_s", num(f.rate_err_per_s)},
                      {"slope_rate_per_s", num(f.slope_rate_per_s)},
                      {"fit_start_s", num(f.fit_start_s)},
                      {"fit_end_s", num(f.fit_end_s)},
                      {"n_used", f.n_used}};
  if (!f.valid) j["reason"] = f.reason;
  return j;
}

nlohmann::json to_json(const PowerLawFit& f) {
  nlohmann::json j = {{"valid", f.valid},           {"exponent", num(f.exponent)},   {"exponent_err", num(f.exponent_err)},
                      {"prefactor", num(f.prefactor)}, {"prefactor_err", num(f.prefactor_err)},
                      {"chi2_reduced", num(f.chi2_reduced)}, {"n", f.n}};
  if (!f.valid) j["reason"] = f.reason;
  return j;
}

nlohmann::json to_json(const BeverlooFit& f) {
  nlohmann::json j = {{"valid", f.valid},       {"c_per_s_per_m2", num(f.c)}, {"c_err_per_s_per_m2", num(f.c_err)},
                      {"k", num(f.k)},          {"k_err", num(f.k_err)},      {"covariance_c_k", num(f.covariance)},
                      {"chi2_reduced", num(f.chi2_reduced)}, {"n", f.n}};
  if (!f.valid) j["reason"] = f.reason;
  return j;
}

nlohmann::json to_json(const RegionStats& r) {
  return {{"valid", r.valid},
          {"x0_m", num(r.region.x0_m)},
          {"x1_m", num(r.region.x1_m)},
          {"y0_m", num(r.region.y0_m)},
          {"y1_m", num(r.region.y1_m)},
          {"n_particles", r.n_particles},
          {"phi", num(r.phi)},
          {"coordination", num(r.coordination)},
          {"mean_overlap_ratio", num(r.mean_overlap_ratio)},
          {"max_overlap_ratio", num(r.max_overlap_ratio)},
          {"pressure_pa", num(r.pressure_pa)},
          {"shear_rate_per_s", num(r.shear_rate_per_s)},
          {"inertial_number", num(r.inertial_number)}};
}

nlohmann::json to_json(const PackingStats& p) {
  return {{"time_s", num(p.time_s)},
          {"fill_height_m", num(p.fill_height_m)},
          {"max_overlap_ratio", num(p.max_overlap_ratio)},
          {"bulk", to_json(p.bulk)},
          {"outlet", to_json(p.outlet)},
          {"notes", p.notes}};
}

nlohmann::json to_json(const Derived& d) {
  return {{"gamma", num(d.gamma)},
          {"c0_m_per_s", num(d.c0_m_per_s)},
          {"grain_speed_m_per_s", num(d.grain_speed_m_per_s)},
          {"grain_speed_definition", "v_G = sqrt(2 G d): speed after free fall through one diameter"},
          {"outlet_fall_speed_m_per_s", num(d.outlet_fall_speed_m_per_s)},
          {"grain_speed_over_c0", num(d.grain_speed_over_c0)},
          {"gravity_m_per_s2", num(d.gravity_m_per_s2)}};
}

}  // namespace silo::analysis
