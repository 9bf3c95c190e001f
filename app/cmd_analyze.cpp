// silo analyze RUN.h5: the waves and the discharge again, from the stored datasets alone.
// Any HDF5 file with /spacetime/vy [time x height], /spacetime/time and /spacetime/height will do;
// /discharge adds the discharge rate, /scene the derived numbers.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <optional>

#include "analysis/derived.h"
#include "analysis/discharge.h"
#include "analysis/json.h"
#include "analysis/wave_tracker.h"
#include "app/commands.h"
#include "app/sampling.h"
#include "app/store/analysis_bridge.h"
#include "app/store/store_reader.h"
#include "app/store_output.h"

namespace silo::app {

int analyze_command(const GlobalOptions&, const std::string& file, bool json) {
  store::StoreReader reader(file);  // StoreError names the file and what is missing
  store::SpacetimeData data = reader.read_spacetime();
  const std::string warning = data.warning;
  const analysis::SpacetimeField field = store::to_field(std::move(data));
  // The run's tracker settings when the file says what scene it holds (silo's own files).
  const auto attributes = reader.read_scene_attributes();
  std::optional<Scene> scene;
  if (!attributes.empty() && reader.written_by_silo()) scene = scene_from_attributes(attributes, file);
  // Both kinds of wave, as silo run measures them: the flow waves ("waves") and the static front.
  const analysis::WaveReport waves = analysis::analyze_spacetime(field, scene ? flow_wave_config(*scene) : analysis::TrackerConfig{});
  const analysis::WaveReport waves_static =
      analysis::analyze_spacetime(field, scene ? static_front_config(*scene) : analysis::TrackerConfig{});
  nlohmann::json j;
  j["file"] = file;
  j["spacetime"] = {{"columns", field.n_times()}, {"heights", field.n_heights()}};
  if (!warning.empty()) j["warning"] = warning;
  j["waves"] = analysis::to_json(waves);
  j["waves_static"] = analysis::to_json(waves_static);
  const store::ExitRecords exits = reader.read_exits();
  analysis::RateFit rate;
  if (!exits.time_s.empty()) {
    rate = analysis::fit_discharge(exits.time_s, 0.0);
    j["discharge"] = analysis::to_json(rate);
    j["particles_discharged"] = exits.time_s.size();
  }
  if (scene) j["derived"] = analysis::to_json(analysis::derived(scene->sim));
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
  for (const analysis::WaveReport* w : {&waves, &waves_static}) {
    std::printf("  %s:\n", w->kind == "flow" ? "flow waves (in the flowing column)" : "static front (above the flowing zone)");
    std::printf("    fronts:      %d\n", w->n_fronts);
    std::printf("    speed:       %s (slant stack %s; lag %s; %s)\n", m(w->speed_m_per_s, "m/s").c_str(),
                m(w->slant_stack_speed_m_per_s, "m/s").c_str(), m(w->lag_speed_m_per_s, "m/s").c_str(),
                w->estimators_agree ? "they agree" : "they DISAGREE beyond their errors, or one is unresolved");
    std::printf("    frequency:   %s\n", m(w->frequency_hz, "Hz").c_str());
    std::printf("    wavelength:  %s\n", m(w->wavelength_m, "m").c_str());
  }
  if (!exits.time_s.empty())
    std::printf("  discharge:   %zu particles; rate %s\n", exits.time_s.size(),
                rate.valid ? (std::to_string(rate.rate_per_s) + " +- " + std::to_string(rate.rate_err_per_s) + " /s").c_str()
                           : ("unresolved (" + rate.reason + ")").c_str());
  return 0;
}

}  // namespace silo::app
