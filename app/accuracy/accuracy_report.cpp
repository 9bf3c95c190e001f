#include "app/accuracy/accuracy_report.h"

#include <algorithm>
#include <cmath>

#include "analysis/json.h"

namespace silo::app {
namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json error_json(const RelativeError& e, double allowed) {
  nlohmann::json j;
  j["value"] = e.resolved ? num(e.value) : nlohmann::json(nullptr);
  j["allowed"] = num(allowed);
  if (e.resolved && std::isfinite(allowed)) j["within"] = e.value <= allowed;
  else j["within"] = nullptr;
  j["difference_in_standard_errors"] = num(e.z);
  if (!e.resolved) j["reason"] = e.reason;
  return j;
}

nlohmann::json values_json(const DrainRun& run) {
  const DrainMeasures& m = run.measures;
  nlohmann::json j;
  analysis::put_measured(j, "discharge_rate", "per_s", metric_value(m, Metric::DischargeRate));
  analysis::put_measured(j, "wave_speed", "m_per_s", m.waves.speed_m_per_s);
  analysis::put_measured(j, "slant_stack_speed", "m_per_s", m.waves.slant_stack_speed_m_per_s);
  analysis::put_measured(j, "lag_speed", "m_per_s", m.waves.lag_speed_m_per_s);
  analysis::put_measured(j, "front_speed", "m_per_s", m.waves.front_speed_m_per_s);
  analysis::put_measured(j, "wave_frequency", "hz", m.waves.frequency_hz);
  analysis::put_measured(j, "passage_frequency", "hz", m.waves.passage_frequency_hz);
  analysis::put_measured(j, "spectral_frequency", "hz", m.waves.spectral_frequency_hz);
  analysis::put_measured(j, "bulk_phi", "", m.bulk_phi);
  j["n_fronts"] = m.waves.n_fronts;
  j["particles_discharged"] = run.discharged;
  j["max_overlap_ratio"] = num(run.max_overlap_ratio);
  return j;
}

// Relative error as a percentage with 2-3 significant digits, "0" for exactly zero, "unresolved" otherwise.
std::string percent(const RelativeError& e) {
  if (!e.resolved) return "unresolved";
  if (e.value == 0) return "0";
  char b[32];
  std::snprintf(b, sizeof b, "%.2g%%", 100 * e.value);
  return b;
}

std::string measured_text(const analysis::Measured& m, const char* unit) {
  char b[200];
  if (m.resolved) std::snprintf(b, sizeof b, "%.5g +- %.2g%s%s", m.value, m.error, *unit ? " " : "", unit);
  else std::snprintf(b, sizeof b, "unresolved (%s)", m.reason.c_str());
  return b;
}

}  // namespace

const RungResult& recommended(const AccuracyResult& r) {
  const RungResult* best = &r.rungs.front();
  for (const auto& x : r.rungs)
    if (x.available && !x.rung.perturbed_start && x.errors.within_allowed && x.speedup > best->speedup) best = &x;
  return *best;
}

const RungResult& recommended_consistent(const AccuracyResult& r) {
  const RungResult* best = &r.rungs.front();
  for (const auto& x : r.rungs)
    if (x.available && !x.rung.perturbed_start && x.errors.consistent && x.speedup > best->speedup) best = &x;
  return *best;
}

double window_median_speedup(const DrainRun& ref, const DrainRun& rung) {
  std::vector<double> ratio;
  const std::size_t n = std::min(ref.window_wall_s.size(), rung.window_wall_s.size());
  for (std::size_t w = 0; w < n; ++w)
    if (rung.window_wall_s[w] > 0 && ref.window_wall_s[w] > 0) ratio.push_back(ref.window_wall_s[w] / rung.window_wall_s[w]);
  if (ratio.empty()) return analysis::kNaN;
  std::sort(ratio.begin(), ratio.end());
  const std::size_t m = ratio.size() / 2;
  return ratio.size() % 2 ? ratio[m] : 0.5 * (ratio[m - 1] + ratio[m]);
}

nlohmann::json to_json(const AccuracyResult& r) {
  nlohmann::json j;
  j["scene"] = r.scene_name;
  j["scene_source"] = r.scene_source;
  j["sets"] = r.user_sets;
  j["particles"] = r.particles;
  j["drain_time_s"] = r.drain_s;
  j["sample_interval_s"] = r.sample_interval_s;
  j["reference_overrides"] = reference_sets();
  j["replica_shift_m"] = kReplicaShift_m;
  nlohmann::json allowed;
  for (const auto& a : kAllowedErrors) allowed[a.key] = num(a.allowed_relative_error);
  j["allowed_relative_errors"] = allowed;
  const RungResult& ref = r.rungs.front();
  j["reference"] = {{"dt_s", ref.run.dt_s}, {"wall_s", ref.run.wall_s}, {"values", values_json(ref.run)}};
  nlohmann::json rungs = nlohmann::json::array();
  for (const auto& x : r.rungs) {
    nlohmann::json k;
    k["name"] = x.rung.name;
    k["description"] = x.rung.description;
    k["overrides"] = x.overrides;
    k["available"] = x.available;
    k["unavailable_reason"] = x.available ? nlohmann::json(nullptr) : nlohmann::json(x.unavailable_reason);
    if (x.available) {
      k["dt_s"] = x.run.dt_s;
      k["steps"] = x.run.steps;
      k["sample_interval_steps"] = x.run.sample_every_steps;
      k["wall_s"] = x.run.wall_s;
      k["speedup"] = num(x.speedup);
      k["speedup_total"] = num(x.speedup_total);
      k["interleaving_windows"] = x.run.window_wall_s.size();
      k["particle_steps_per_s"] = num(x.particle_steps_per_s);
      k["values"] = values_json(x.run);
      nlohmann::json errs;
      for (const auto& a : kAllowedErrors) errs[a.key] = error_json(x.errors.metric[static_cast<int>(a.metric)], a.allowed_relative_error);
      k["relative_errors"] = errs;
      k["estimator_relative_errors"] = {
          {"slant_stack_speed", error_json(x.errors.slant_stack_speed, analysis::kNaN)},
          {"lag_speed", error_json(x.errors.lag_speed, analysis::kNaN)},
          {"front_speed", error_json(x.errors.front_speed, analysis::kNaN)},
          {"passage_frequency", error_json(x.errors.passage_frequency, analysis::kNaN)},
          {"spectral_frequency", error_json(x.errors.spectral_frequency, analysis::kNaN)},
      };
      k["within_allowed"] = x.errors.within_allowed;
      k["outside_allowed"] = x.errors.outside;
      k["consistent_with_reference"] = x.errors.consistent;
      k["inconsistent"] = x.errors.inconsistent;
    } else {
      k["within_allowed"] = false;
      k["consistent_with_reference"] = false;
    }
    rungs.push_back(k);
  }
  j["rungs"] = rungs;
  const RungResult& best = recommended(r);
  j["recommended"] = {{"rung", best.rung.name},
                      {"speedup", num(best.speedup)},
                      {"sets", best.overrides},
                      {"toml", overrides_as_toml(best.overrides)}};
  const RungResult& cons = recommended_consistent(r);
  j["recommended_consistent"] = {{"rung", cons.rung.name}, {"speedup", num(cons.speedup)}, {"sets", cons.overrides}};
  return j;
}

void print_report(const AccuracyResult& r, std::FILE* out) {
  const RungResult& ref = r.rungs.front();
  std::fprintf(out, "silo accuracy: %s (%zu particles), %.3g s of drain per rung, spacetime sampled every %.3g s\n",
               r.scene_name.c_str(), r.particles, r.drain_s, r.sample_interval_s);
  const DrainMeasures& m = ref.run.measures;
  std::fprintf(out, "reference (dt = %.3g s): discharge %s; wave speed %s; frequency %s; bulk phi %s\n\n", ref.run.dt_s,
               measured_text(metric_value(m, Metric::DischargeRate), "/s").c_str(), measured_text(m.waves.speed_m_per_s, "m/s").c_str(),
               measured_text(m.waves.frequency_hz, "Hz").c_str(), measured_text(m.bulk_phi, "").c_str());
  std::fprintf(out, "%-17s %-9s %-8s %-8s %-10s", "rung", "dt_s", "speed-up", "(total)", "p-steps/s");
  for (const auto& a : kAllowedErrors) std::fprintf(out, " %-12s", a.label);
  std::fprintf(out, " within? consistent?\n%-17s %-9s %-8s %-8s %-10s", "allowed", "", "", "", "");
  for (const auto& a : kAllowedErrors) {
    char b[32];
    if (std::isfinite(a.allowed_relative_error)) std::snprintf(b, sizeof b, "%.3g%%", 100 * a.allowed_relative_error);
    else std::snprintf(b, sizeof b, "(unbounded)");
    std::fprintf(out, " %-12s", b);
  }
  std::fprintf(out, "\n");
  std::vector<std::string> notes;
  for (const auto& x : r.rungs) {
    if (!x.available) {
      std::fprintf(out, "%-17s not available: %s\n", x.rung.name.c_str(), x.unavailable_reason.c_str());
      continue;
    }
    std::fprintf(out, "%-17s %-9.3g %-8.3g %-8.3g %-10.3g", x.rung.name.c_str(), x.run.dt_s, x.speedup, x.speedup_total,
                 x.particle_steps_per_s);
    for (const auto& a : kAllowedErrors) {
      const RelativeError& e = x.errors.metric[static_cast<int>(a.metric)];
      std::fprintf(out, " %-12s", percent(e).c_str());
      const bool ref_resolved = a.metric == Metric::SpacetimeL2 || metric_value(m, a.metric).resolved;
      if (!e.resolved && ref_resolved) notes.push_back(x.rung.name + " " + a.key + ": " + e.reason);
    }
    std::fprintf(out, " %-7s %s\n", x.errors.within_allowed ? "yes" : "no", x.errors.consistent ? "yes" : "no");
  }
  for (const auto& a : kAllowedErrors) {
    if (a.metric == Metric::SpacetimeL2) continue;
    const analysis::Measured v = metric_value(m, a.metric);
    if (!v.resolved) notes.push_back(std::string(a.key) + ": not judged, unresolved in the reference (" + v.reason + ")");
  }
  // The chaos floor: a bound below the replica's error cannot be met by any rung at this drain length.
  for (const auto& x : r.rungs) {
    if (!x.available || !x.rung.perturbed_start) continue;
    for (const auto& a : kAllowedErrors) {
      const RelativeError& e = x.errors.metric[static_cast<int>(a.metric)];
      if (e.resolved && std::isfinite(a.allowed_relative_error) && e.value > a.allowed_relative_error)
        notes.push_back(std::string("the replica's ") + a.key + " error exceeds its bound: at this drain length the bound is below the chaos floor (drain longer)");
    }
  }
  for (const auto& x : r.rungs)
    if (x.available && !x.errors.inconsistent.empty())
      for (const auto& o : x.errors.inconsistent) notes.push_back(x.rung.name + " significantly off: " + o);
  if (!notes.empty()) {
    std::fprintf(out, "\nnotes:\n");
    for (const auto& n : notes) std::fprintf(out, "  %s\n", n.c_str());
  }
  const RungResult& best = recommended(r);
  std::fprintf(out, "\nrecommended fidelity for %s: %s (speed-up %.3g, within every allowed error)\n", r.scene_name.c_str(),
               best.rung.name.c_str(), best.speedup);
  std::string sets;
  for (const auto& s : best.overrides) sets += " --set " + s;
  std::fprintf(out, " %s\n  in the scene file:\n", sets.c_str());
  const std::string toml = overrides_as_toml(best.overrides);
  std::size_t pos = 0;
  while (pos < toml.size()) {
    const auto nl = toml.find('\n', pos);
    std::fprintf(out, "    %s\n", toml.substr(pos, nl - pos).c_str());
    pos = nl == std::string::npos ? toml.size() : nl + 1;
  }
  const RungResult& cons = recommended_consistent(r);
  if (&cons != &best) {
    std::string cs;
    for (const auto& s : cons.overrides) cs += " --set " + s;
    std::fprintf(out, "fastest rung consistent with the reference (each metric within its bound or within %.0f standard errors): %s (speed-up %.3g)\n %s\n",
                 kSignificantZ, cons.rung.name.c_str(), cons.speedup, cs.c_str());
  }
}

}  // namespace silo::app
