// silo bench: throughput of the flow phase of a settled scene, in particle-steps per second,
// with the time per named phase and the cost of spacetime sampling at the default interval.
#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/lammps_export.h"
#include "app/packing_cache.h"
#include "app/run/in_situ_run.h"
#include "app/sampling.h"
#include "app/scene_file.h"

namespace silo::app {
namespace {
// Peak resident memory of the process so far (getrusage reports kilobytes on Linux).
double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);
}
}  // namespace

int bench_command(const GlobalOptions& g, const BenchOptions& o) {
  Scene scene = load_scene(o.scene, o.sets);
  if (o.threads > 0) scene.sim.threads = o.threads;
  Progress progress(g.quiet);
  Prepared prep = prepare_settled(scene.sim, progress, !g.no_cache);
  sim::Engine& e = *prep.engine;
  if (!o.export_lammps.empty()) write_lammps_data(o.export_lammps, e);

  e.step(o.warmup);
  e.phase_times() = {};
  // The flow phase: an InSituRun that only samples (no frames), in chunks of the sample interval
  // from here; its stepping and its sampling are timed apart, and particle-steps are counted chunk by
  // chunk as particles leave.
  RunSchedule schedule;
  schedule.sample_every = sample_every_steps(scene);
  schedule.sample_origin = e.step_count();
  schedule.sample_at_end = true;
  schedule.end_step = e.step_count() + o.steps;
  InSituRun run(scene, std::move(prep.engine), std::move(schedule));
  run.advance(RunSchedule::kNoEnd);
  if (!run.error().empty()) throw sim::SimError(run.error());
  const int sample_every = run.schedule().sample_every;
  const double particle_steps = run.particle_steps(), sampling_s = run.sampling_wall_s();
  const double step_wall = run.stepping_wall_s();
  const auto& t = e.phase_times();
  const double rate = particle_steps / step_wall;
  nlohmann::json j = {
      {"scene", scene.name},
      {"particles", e.particle_count()},
      {"steps", o.steps},
      {"threads", scene.sim.threads},
      {"dt_s", scene.sim.dt_s},
      {"wall_s", step_wall},
      {"particle_steps_per_s", rate},
      {"steps_per_s", o.steps / step_wall},
      {"phases_s",
       {{"neighbours", t.neighbours_s}, {"contacts", t.pair_kernel_s}, {"walls", t.particle_pass_s},
        {"integration", t.separate_kick_drift_s}, {"checks", t.checks_s}}},  // keys kept from before the renaming (docs/bench.md)
      // The same times under the names of what they time (sim::PhaseTimes).
      {"phase_times_s",
       {{"neighbours_s", t.neighbours_s}, {"pair_kernel_s", t.pair_kernel_s}, {"particle_pass_s", t.particle_pass_s},
        {"separate_kick_drift_s", t.separate_kick_drift_s}, {"checks_s", t.checks_s}}},
      {"neighbour_builds", e.neighbours().builds},
      {"pairs", e.neighbours().pair_count()},
      {"sampling",
       {{"interval_steps", sample_every},
        {"interval_s", sample_every * scene.sim.dt_s},
        {"wall_s", sampling_s},
        {"fraction_of_step_time", sampling_s / step_wall}}},
      {"settled_from_cache", prep.from_cache},
      {"peak_rss_bytes", peak_rss_bytes()},
      {"peak_rss_bytes_per_particle", peak_rss_bytes() / static_cast<double>(std::max<std::size_t>(1, e.particle_count()))},
      {"discharged", e.exits().size()},
  };
  if (o.json) {
    std::cout << j.dump(2) << std::endl;
    return 0;
  }
  std::printf("silo bench: %s, %zu particles, %d steps of flow, %d threads\n", scene.name.c_str(), e.particle_count(), o.steps,
              scene.sim.threads);
  std::printf("  throughput    %.3e particle-steps/s (%.0f steps/s)\n", rate, o.steps / step_wall);
  const double tot = t.total();
  auto row = [&](const char* name, double s) { std::printf("  %-13s %8.3f s  %5.1f%%\n", name, s, 100 * s / tot); };
  row("neighbours", t.neighbours_s);
  row("pair kernel", t.pair_kernel_s);         // JSON key "contacts"
  row("particle pass", t.particle_pass_s);     // pair sums, walls, drag, fused kick and drift (JSON key "walls")
  row("kick+drift", t.separate_kick_drift_s);  // the unfused rest (JSON key "integration")
  row("checks", t.checks_s);
  std::printf("  memory        %.0f MB peak (%.0f bytes per particle)\n", peak_rss_bytes() / 1e6,
              peak_rss_bytes() / static_cast<double>(std::max<std::size_t>(1, e.particle_count())));
  std::printf("  sampling      %8.3f s  %5.1f%% of step time (every %d steps = %.2g s)\n", sampling_s, 100 * sampling_s / step_wall,
              sample_every, sample_every * scene.sim.dt_s);
  return 0;
}

}  // namespace silo::app
