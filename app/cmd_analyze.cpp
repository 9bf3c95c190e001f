// silo analyze RUN.h5: the waves and the discharge again, from the stored datasets alone.
// Any HDF5 file with /spacetime/vy [time x height], /spacetime/time and /spacetime/height will do;
// /discharge adds the discharge rate. The tracker settings and the derived numbers come from the
// file's /scene (silo's files) or, for a foreign file (e.g. a LAMMPS recording), from the built-in
// default scene with --youngs-modulus-pa, --gravity-g, --diameter-m (and --outlet-width-m) over it;
// the output says which values were assumed. Given for a silo file, the options win over its /scene
// (and the output says so).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "analysis/derived.h"
#include "analysis/discharge.h"
#include "analysis/json.h"
#include "analysis/wave_tracker.h"
#include "app/commands.h"
#include "app/replicas.h"
#include "app/sampling.h"
#include "app/scene_file.h"
#include "app/store/analysis_bridge.h"
#include "app/store/store_probe.h"
#include "app/store/store_reader.h"
#include "app/store_output.h"

namespace silo::app {

namespace {

std::string number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The scene whose tracker settings and derived numbers apply to the file, and notes saying where its
// values came from.
Scene analysis_scene(const store::StoreReader& reader, const AnalyzeOptions& o, std::vector<std::string>& notes) {
  struct Value {
    double given;
    const char* option;
    const char* what;
    const char* unit;
    double sim::SimConfig::*field;
  };
  const Value values[] = {
      {o.youngs_modulus_pa, "--youngs-modulus-pa", "E", " Pa", &sim::SimConfig::youngs_modulus_pa},
      {o.gravity_g, "--gravity-g", "G", " g", &sim::SimConfig::gravity_g},
      {o.diameter_m, "--diameter-m", "d", " m", &sim::SimConfig::diameter_m},
  };
  const auto attributes = reader.read_scene_attributes();
  const bool has_scene = !attributes.empty() && reader.written_by_silo();
  Scene scene = has_scene ? scene_from_store(reader, o.file) : load_scene("");
  std::string assumed;
  if (std::isfinite(o.outlet_width_m)) {
    if (has_scene && scene.sim.outlet_width_m != o.outlet_width_m)
      notes.push_back("--outlet-width-m " + number(o.outlet_width_m) + " replaces the file's /scene value " +
                      number(scene.sim.outlet_width_m) + " m");
    scene.sim.outlet_width_m = o.outlet_width_m;
  }
  for (const Value& v : values) {
    if (std::isfinite(v.given)) {
      if (has_scene && scene.sim.*v.field != v.given)
        notes.push_back(std::string(v.option) + " " + number(v.given) + " replaces the file's /scene value " +
                        number(scene.sim.*v.field) + v.unit);
      scene.sim.*v.field = v.given;
    } else if (!has_scene) {
      assumed += std::string(assumed.empty() ? "" : ", ") + v.what + " = " + number(scene.sim.*v.field) + v.unit + " (" +
                 v.option + ")";
    }
  }
  if (!has_scene) {
    if (!assumed.empty())
      notes.push_back("no /scene in the file: assumed the built-in default scene's " + assumed +
                      "; give the options to use the values of the run that made it");
    notes.push_back("no /scene in the file: taken from the built-in default scene: density " +
                    number(scene.sim.density_kg_per_m3) + " kg/m^3" +
                    (std::isfinite(o.outlet_width_m) ? std::string()
                                                     : ", outlet width D = " + number(scene.sim.outlet_width_m) +
                                                           " m (--outlet-width-m; derived numbers only)"));
  }
  return scene;
}

// The analysis of one file: what `silo analyze FILE --json` prints (and the reports, for the text).
struct FileAnalysis {
  nlohmann::json json;
  analysis::WaveReport waves, waves_static;
  analysis::RateFit rate;
  std::size_t discharged = 0, columns = 0, heights = 0;
  std::string warning;
  std::vector<std::string> notes;
  Scene scene;
};

FileAnalysis analyze_file(const AnalyzeOptions& o) {
  FileAnalysis a;
  const std::string& file = o.file;
  store::refuse_if_reading_crashes(file, store::read_for_analysis);  // damaged metadata can crash HDF5 (app/store/store_probe.h)
  store::StoreReader reader(file);  // StoreError names the file and what is missing
  store::SpacetimeData data = reader.read_spacetime();
  a.warning = data.warning;
  analysis::SpacetimeField field = store::to_field(std::move(data));
  // The real run's tracker settings, for the file's scene or the one the options describe: both kinds
  // of wave, as silo run measures them (the flow waves "waves" and the static front "waves_static").
  a.scene = analysis_scene(reader, o, a.notes);
  const Scene& scene = a.scene;
  // The filters' windows keep their length in seconds at the file's own sample interval; a file
  // sampled at least twice as finely as silo's rule for its c0 (2 bins per sample at c0) is first
  // averaged in time to about that rule: the slant stack's slowest trial speed and its lines' memory
  // are in samples (a 1 ms LAMMPS record at E = 1e4, 20 times finer, found no slant-stack peak).
  auto median_interval = [](const analysis::SpacetimeField& f) {
    std::vector<double> steps;
    for (std::size_t k = 1; k < f.time_s.size() && steps.size() < 4096; ++k) steps.push_back(f.time_s[k] - f.time_s[k - 1]);
    if (steps.empty()) return analysis::kNaN;
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    return steps[steps.size() / 2];
  };
  a.columns = field.n_times();
  a.heights = field.n_heights();
  double interval = median_interval(field);
  std::size_t averaged_over = 1;
  const double rule = analysis::recommended_sample_interval_s(std::sqrt(scene.sim.youngs_modulus_pa / scene.sim.density_kg_per_m3),
                                                              scene.output.bin_height_m, scene.sim.dt_s);
  if (interval > 0 && rule >= 2 * interval) {
    const auto k = static_cast<std::size_t>(rule / interval);
    field = analysis::average_in_time(field, k);
    a.notes.push_back("the file is sampled every " + number(interval) + " s, " + std::to_string(k) +
                      " times finer than silo's rule for this E (" + number(rule) + " s): averaged over " + std::to_string(k) +
                      " samples before the analysis");
    interval = median_interval(field);
    averaged_over = k;
  }
  a.waves = analysis::analyze_spacetime(field, flow_wave_config(scene, 0, interval));
  a.waves_static = analysis::analyze_spacetime(field, static_front_config(scene, 0, interval));
  nlohmann::json& j = a.json;
  j["file"] = file;
  j["spacetime"] = {{"columns", a.columns}, {"heights", a.heights}, {"averaged_over_samples", averaged_over},
                    {"analysed_sample_interval_s", interval}};
  if (!a.warning.empty()) j["warning"] = a.warning;
  if (!a.notes.empty()) j["notes"] = a.notes;
  j["scene_values"] = {{"youngs_modulus_pa", scene.sim.youngs_modulus_pa},
                       {"gravity_g", scene.sim.gravity_g},
                       {"diameter_m", scene.sim.diameter_m},
                       {"density_kg_per_m3", scene.sim.density_kg_per_m3},
                       {"outlet_width_m", scene.sim.outlet_width_m},
                       {"from", reader.written_by_silo() && !reader.read_scene_attributes().empty()
                                    ? "the file's /scene"
                                    : "the built-in default scene and the command line"}};
  j["waves"] = analysis::to_json(a.waves);
  j["waves_static"] = analysis::to_json(a.waves_static);
  const store::ExitRecords exits = reader.read_exits();
  a.discharged = exits.time_s.size();
  if (!exits.time_s.empty()) {
    a.rate = analysis::fit_discharge(exits.time_s, 0.0);
    j["discharge"] = analysis::to_json(a.rate);
    j["particles_discharged"] = exits.time_s.size();
  }
  j["derived"] = analysis::to_json(analysis::derived(scene.sim));
  return a;
}

}  // namespace

int analyze_command(const GlobalOptions& g, const AnalyzeOptions& o) {
  if (std::filesystem::is_directory(o.file)) return reanalyze_replicas_command(g, o);
  const FileAnalysis a = analyze_file(o);
  const std::string& file = o.file;
  const bool json = o.json;
  const auto& j = a.json;
  const auto& waves = a.waves;
  const auto& waves_static = a.waves_static;
  const auto& rate = a.rate;
  const auto& notes = a.notes;
  const auto& warning = a.warning;
  const Scene& scene = a.scene;
  if (json) {
    std::cout << j.dump(2) << std::endl;
    return 0;
  }
  auto m = [](const analysis::Measured& x, const char* unit) {
    char b[200];
    if (x.resolved) std::snprintf(b, sizeof b, "%.4g +- %.2g %s", x.value, x.error, unit);
    else std::snprintf(b, sizeof b, "unresolved (%s)", x.reason.c_str());
    return std::string(b);
  };
  std::printf("silo analyze %s: %zu columns x %zu heights\n", file.c_str(), a.columns, a.heights);
  if (!warning.empty()) std::printf("  warning: %s\n", warning.c_str());
  for (const std::string& n : notes) std::printf("  note: %s\n", n.c_str());
  {
    const analysis::Derived d = analysis::derived(scene.sim);
    std::printf("  scene:       E = %.6g Pa, G = %.6g g, d = %.6g m: c0 = %.6g m/s, Gamma = %.4g, v_G = %.4g m/s\n",
                scene.sim.youngs_modulus_pa, scene.sim.gravity_g, scene.sim.diameter_m, d.c0_m_per_s, d.gamma,
                d.grain_speed_m_per_s);
  }
  for (const analysis::WaveReport* w : {&waves, &waves_static}) {
    std::printf("  %s:\n", w->kind == "flow" ? "flow waves (in the flowing column)" : "static front (above the flowing zone)");
    std::printf("    fronts:      %d\n", w->n_fronts);
    std::printf("    speed:       %s (slant stack %s; lag %s; %s)\n", m(w->speed_m_per_s, "m/s").c_str(),
                m(w->slant_stack_speed_m_per_s, "m/s").c_str(), m(w->lag_speed_m_per_s, "m/s").c_str(),
                w->estimators_agree ? "they agree" : "they DISAGREE beyond their errors, or one is unresolved");
    std::printf("    frequency:   %s\n", m(w->frequency_hz, "Hz").c_str());
    std::printf("    wavelength:  %s\n", m(w->wavelength_m, "m").c_str());
    if (w->kind == "static_front")
      std::printf("    opening front (first arrivals at %lld heights): %s\n", static_cast<long long>(w->first_arrival_heights),
                  m(w->first_arrival_speed_m_per_s, "m/s").c_str());
  }
  if (a.discharged > 0)
    std::printf("  discharge:   %zu particles; rate %s\n", a.discharged,
                rate.valid ? (std::to_string(rate.rate_per_s) + " +- " + std::to_string(rate.rate_err_per_s) + " /s").c_str()
                           : ("unresolved (" + rate.reason + ")").c_str());
  return 0;
}

int reanalyze_replicas_command(const GlobalOptions& g, const AnalyzeOptions& o) {
  // DIR/replicas.json lists the replicas; each one's run.h5 is analysed again and its waves replace those
  // of its summary.json (in memory only: the run's own files are not touched), and the replica statistics
  // are computed again, into DIR/replicas_reanalyzed.json (the analysis changed, not the runs).
  const std::filesystem::path dir(o.file);
  const std::filesystem::path index = dir / "replicas.json";
  if (!std::filesystem::exists(index))
    throw std::runtime_error(o.file + " is a directory without replicas.json: give a run.h5, or the output folder of silo run --replicas");
  std::ifstream f(index);
  const nlohmann::json rep = nlohmann::json::parse(f);
  std::vector<nlohmann::json> summaries;
  std::vector<std::uint64_t> seeds;
  for (const nlohmann::json& run : rep.value("runs", nlohmann::json::array())) {
    const std::filesystem::path rdir = dir / run.value("dir", "");
    const std::filesystem::path summary_path = rdir / "summary.json", h5 = rdir / "run.h5";
    if (run.value("exit_code", 1) != 0 || !std::filesystem::exists(summary_path) || !std::filesystem::exists(h5)) {
      if (!g.quiet) std::fprintf(stderr, "replicas: %s skipped (not completed, or no run.h5)\n", rdir.string().c_str());
      continue;
    }
    std::ifstream sf(summary_path);
    nlohmann::json s = nlohmann::json::parse(sf);
    AnalyzeOptions ro = o;
    ro.file = h5.string();
    if (!g.quiet) std::fprintf(stderr, "replicas: analysing %s\n", ro.file.c_str());
    const FileAnalysis a = analyze_file(ro);
    s["waves"] = a.json["waves"];
    s["waves_static"] = a.json["waves_static"];
    summaries.push_back(std::move(s));
    seeds.push_back(run.value("seed", std::uint64_t{0}));
  }
  nlohmann::json agg = aggregate_replicas(summaries, seeds);
  agg["scene"] = rep.value("scene", "");
  agg["reanalyzed_from"] = index.string();
  agg["replicas_reanalyzed"] = summaries.size();
  const std::string out = (dir / "replicas_reanalyzed.json").string();
  {
    std::ofstream w(out + ".partial");
    w << agg.dump(2) << "\n";
  }
  std::filesystem::rename(out + ".partial", out);
  if (o.json) {
    std::cout << agg.dump(2) << std::endl;
  } else {
    std::printf("silo analyze %s: %zu replicas analysed again -> %s\n", o.file.c_str(), summaries.size(), out.c_str());
    print_replica_table(agg, summaries.size());
  }
  return 0;
}

}  // namespace silo::app
