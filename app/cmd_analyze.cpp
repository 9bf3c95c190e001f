// silo analyze RUN.h5: the waves and the discharge again, from the stored datasets alone.
// Any HDF5 file with /spacetime/vy [time x height], /spacetime/time and /spacetime/height will do;
// /discharge adds the discharge rate. The tracker settings and the derived numbers come from the
// file's /scene (silo's files) or, for a foreign file (e.g. a LAMMPS recording), from the built-in
// default scene with --youngs-modulus-pa, --gravity-g, --diameter-m (and --outlet-width-m) over it;
// the output says which values were assumed. Given for a silo file, the options win over its /scene
// (and the output says so).
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "analysis/derived.h"
#include "analysis/discharge.h"
#include "analysis/json.h"
#include "analysis/wave_tracker.h"
#include "app/commands.h"
#include "app/sampling.h"
#include "app/scene_file.h"
#include "app/store/analysis_bridge.h"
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
  Scene scene = has_scene ? scene_from_attributes(attributes, o.file) : load_scene("");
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

}  // namespace

int analyze_command(const GlobalOptions&, const AnalyzeOptions& o) {
  const std::string& file = o.file;
  const bool json = o.json;
  store::StoreReader reader(file);  // StoreError names the file and what is missing
  store::SpacetimeData data = reader.read_spacetime();
  const std::string warning = data.warning;
  const analysis::SpacetimeField field = store::to_field(std::move(data));
  // The real run's tracker settings, for the file's scene or the one the options describe: both kinds
  // of wave, as silo run measures them (the flow waves "waves" and the static front "waves_static").
  std::vector<std::string> notes;
  const Scene scene = analysis_scene(reader, o, notes);
  const analysis::WaveReport waves = analysis::analyze_spacetime(field, flow_wave_config(scene));
  const analysis::WaveReport waves_static = analysis::analyze_spacetime(field, static_front_config(scene));
  nlohmann::json j;
  j["file"] = file;
  j["spacetime"] = {{"columns", field.n_times()}, {"heights", field.n_heights()}};
  if (!warning.empty()) j["warning"] = warning;
  if (!notes.empty()) j["notes"] = notes;
  j["scene_values"] = {{"youngs_modulus_pa", scene.sim.youngs_modulus_pa},
                       {"gravity_g", scene.sim.gravity_g},
                       {"diameter_m", scene.sim.diameter_m},
                       {"density_kg_per_m3", scene.sim.density_kg_per_m3},
                       {"outlet_width_m", scene.sim.outlet_width_m},
                       {"from", reader.written_by_silo() && !reader.read_scene_attributes().empty()
                                    ? "the file's /scene"
                                    : "the built-in default scene and the command line"}};
  j["waves"] = analysis::to_json(waves);
  j["waves_static"] = analysis::to_json(waves_static);
  const store::ExitRecords exits = reader.read_exits();
  analysis::RateFit rate;
  if (!exits.time_s.empty()) {
    rate = analysis::fit_discharge(exits.time_s, 0.0);
    j["discharge"] = analysis::to_json(rate);
    j["particles_discharged"] = exits.time_s.size();
  }
  j["derived"] = analysis::to_json(analysis::derived(scene.sim));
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
  std::printf("silo analyze %s: %zu columns x %zu heights\n", file.c_str(), field.n_times(), field.n_heights());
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
  if (!exits.time_s.empty())
    std::printf("  discharge:   %zu particles; rate %s\n", exits.time_s.size(),
                rate.valid ? (std::to_string(rate.rate_per_s) + " +- " + std::to_string(rate.rate_err_per_s) + " /s").c_str()
                           : ("unresolved (" + rate.reason + ")").c_str());
  return 0;
}

}  // namespace silo::app
