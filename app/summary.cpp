#include "app/summary.h"
#include "app/version.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "analysis/derived.h"
#include "analysis/json.h"
#include "app/packing_cache.h"
#include "app/render_output.h"
#include "app/scene_keys.h"

namespace silo::app {
namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json scene_json(const Scene& s) {
  nlohmann::json j;
  for (const auto& k : scene_keys()) {
    const double v = k.number(s);
    if (k.type == KeyType::Real || k.type == KeyType::Integer) j[k.name] = v;
    else if (k.type == KeyType::Boolean) j[k.name] = v != 0;
    else if (k.type == KeyType::RealList) j[k.name] = nlohmann::json::parse(k.get(s));
    else j[k.name] = nlohmann::json::parse(k.get(s));  // quoted text
  }
  j["source"] = s.source;
  if (!s.base.empty()) j["base"] = s.base;
  return j;
}

}  // namespace

void write_summary(OutputDir& out, const RunRecord& r) {
  const Scene& s = *r.scene;
  nlohmann::json j;
  j["silo_version"] = silo_version();
  j["silo_commit"] = silo_commit();
  j["scene"] = scene_json(s);
  j["status"] = !r.error.empty() ? "failed" : (r.interrupted ? "interrupted" : "completed");
  if (!r.error.empty()) j["error"] = r.error;
  if (r.interrupted) {
    j["interrupted"] = {{"signal", r.interrupt_signal}, {"at_simulated_time_s", r.simulated_s}, {"at_step", r.steps},
                        {"phase", r.interrupted_while_settling ? "settle" : "drain"}};
  }
  j["settle"] = {{"simulated_s", r.settle.settle_time_s},
                 {"steps", r.settle.settle_steps},
                 {"kinetic_energy_per_particle_j", r.settle.ke_per_particle_j},
                 {"converged", r.settle.converged},
                 {"from_cache", r.settled_from_cache},
                 {"damping_per_s", r.settle_damping_per_s > 0 ? r.settle_damping_per_s : s.sim.settle_damping_per_s},
                 {"init", s.sim.init == sim::InitMethod::Lattice ? "lattice" : "random"}};
  j["steps"] = r.steps;
  j["simulated_time_s"] = r.simulated_s;
  j["wall_time_s"] = r.wall_s;
  j["drain_wall_time_s"] = r.drain_wall_s;
  if (r.sim_threads > 0) {
    j["threads"] = {{"simulation", r.sim_threads}};
    if (!r.threads_choice.empty()) j["threads"]["chosen_by"] = r.threads_choice;
  }
  j["particle_steps_per_s"] = r.drain_wall_s > 0 ? r.particle_steps / r.drain_wall_s : 0.0;
  j["particles_discharged"] = r.discharged;
  j["particles_left"] = r.particles_left;
  j["discharge"] = analysis::to_json(r.discharge);
  j["max_overlap_ratio"] = r.max_overlap_ratio;
  j["packing_settled"] = analysis::to_json(r.packing_settled);
  if (r.resumed_from_step >= 0) {
    // A resumed run starts from its checkpoint, mid-drain: there is no settled packing to measure.
    j["packing_settled"]["notes"].push_back("measured at the resume point (step " + std::to_string(r.resumed_from_step) +
                                            "), not after the settle: the settled packing is in the first run's summary");
    j["packing_settled"]["measured_at"] = "resume point";
  }
  j["packing_mid_drain"] = analysis::to_json(r.packing_flow);
  j["bulk_volume_fraction"] = number_or_null(r.packing_settled.bulk.phi);
  j["coordination_number"] = number_or_null(r.packing_settled.bulk.coordination);
  j["inertial_number_bulk"] = number_or_null(r.packing_flow.bulk.inertial_number);
  j["inertial_number_outlet"] = number_or_null(r.packing_flow.outlet.inertial_number);
  j["derived"] = analysis::to_json(analysis::derived(s.sim));
  j["spacetime_sample_interval_s"] = r.sample_interval_s;
  j["waves"] = analysis::to_json(r.waves.flow);
  j["waves_static"] = analysis::to_json(r.waves.static_front);
  j["frames_drawn"] = r.frames_drawn;
  if (std::find(r.outputs.begin(), r.outputs.end(), "movie.mp4") != r.outputs.end())
    j["movie"] = {{"fps", s.output.movie_fps},
                  {"simulated_s_per_movie_s", number_or_null(movie_simulated_s_per_movie_s(s))},
                  {"crf", s.output.movie_crf},
                  {"preset", s.output.movie_preset},
                  {"comment", movie_comment(s)}};
  if (r.vtk_frame_write_median_s > 0) j["vtk"] = {{"frame_write_median_s", r.vtk_frame_write_median_s}};
  if (r.render_draw_median_s > 0) {
    j["render"] = {{"draw_median_s", r.render_draw_median_s},
                   {"png_encode_median_s", r.render_encode_median_s},
                   {"movie_write_median_s", r.render_movie_median_s}};
    for (const auto& [name, s] : r.render_phases_median_s) j["render"]["draw_" + name + "_median_s"] = s;
    if (r.render_encoder_cpu_per_frame_s > 0) j["render"]["movie_encoder_cpu_per_frame_s"] = r.render_encoder_cpu_per_frame_s;
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.state_hash));
  j["state_hash"] = hash;
  if (r.resumed_from_step >= 0) j["resumed_from_step"] = r.resumed_from_step;
  // A settle that stopped at its cap above its KE target is a warning, whoever assembled the record.
  std::vector<std::string> warnings = r.warnings;
  if (r.settle.settle_steps > 0 && !r.settle.converged) {
    const std::string w = settle_warning(r.settle, s.sim);
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.insert(warnings.begin(), w);
  }
  j["warnings"] = warnings;
  j["outputs"] = r.outputs;
  const std::string path = out.temp_path("summary.json");
  std::ofstream f(path);
  f << j.dump(2) << "\n";
}

std::vector<std::string> list_outputs(const OutputDir& out, bool resumed) {
  namespace fs = std::filesystem;
  const fs::path dir(out.path());
  std::vector<std::string> names;
  auto add = [&](const std::string& n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  if (resumed) add("run.h5");  // reopened in place, not registered
  for (const std::string& n : out.committed_names())
    if (n != "summary.json" && (fs::exists(dir / n) || fs::exists(dir / (n + ".partial")))) add(n);
  for (const char* n : {"movie.mp4", "spacetime.png", "spacetime_anomaly.png"})
    if (fs::exists(dir / n)) add(n);
  auto count = [&](const char* folder, const char* ext) {
    std::error_code ec;
    int n = 0;
    if (fs::is_directory(dir / folder, ec))
      for (const auto& e : fs::directory_iterator(dir / folder, ec)) n += e.path().extension() == ext;
    return n;
  };
  if (const int n = count("frames", ".png")) add("frames/ (" + std::to_string(n) + " PNG)");
  if (const int n = count("vtk", ".vtp")) add("vtk/ (" + std::to_string(n) + " VTP)");
  add("summary.json");
  return names;
}

void print_run_summary(const RunRecord& r, const std::string& dir, bool quiet) {
  if (quiet) return;
  auto m = [](const analysis::Measured& x, const char* unit) {
    char b[160];
    if (x.resolved) std::snprintf(b, sizeof b, "%.4g +- %.2g %s", x.value, x.error, unit);
    else std::snprintf(b, sizeof b, "unresolved (%s)", x.reason.c_str());
    return std::string(b);
  };
  std::printf("silo run: %s -> %s/\n", r.scene->name.c_str(), dir.c_str());
  std::printf("  %s: %lld steps, %.3f s simulated in %.1f s (%.3g particle-steps/s)\n",
              r.error.empty() ? (r.interrupted ? "interrupted" : "completed") : "FAILED", static_cast<long long>(r.steps),
              r.simulated_s, r.wall_s, r.drain_wall_s > 0 ? r.particle_steps / r.drain_wall_s : 0.0);
  std::printf("  discharged %lld particles; rate %s\n", static_cast<long long>(r.discharged),
              r.discharge.valid ? (std::to_string(r.discharge.rate_per_s) + " +- " + std::to_string(r.discharge.rate_err_per_s) + " /s").c_str()
                                : ("unresolved (" + r.discharge.reason + ")").c_str());
  std::printf("  flow waves: speed %s; frequency %s; wavelength %s\n", m(r.waves.flow.speed_m_per_s, "m/s").c_str(),
              m(r.waves.flow.frequency_hz, "Hz").c_str(), m(r.waves.flow.wavelength_m, "m").c_str());
  if (r.waves.flow.speed_m_per_s.resolved)
    std::printf("    (errors within this run; other packings of the scene scatter more: --replicas N gives the spread)\n");
  std::printf("  static front: %d fronts; speed %s; opening front (first arrivals) %s\n", r.waves.static_front.n_fronts,
              m(r.waves.static_front.speed_m_per_s, "m/s").c_str(),
              m(r.waves.static_front.first_arrival_speed_m_per_s, "m/s").c_str());
  std::printf("  packing: bulk phi %.3f, coordination %.2f, max delta/R %.3f\n", r.packing_settled.bulk.phi,
              r.packing_settled.bulk.coordination, r.max_overlap_ratio);
}

}  // namespace silo::app
