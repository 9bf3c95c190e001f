// silo accuracy: speed against error for the fidelity ladder (docs/accuracy.md).
//
// The reference (quasi-2D, double, the scene's fixed dt) is settled once (or read from the packing
// cache) and opened; its checkpoint at the opening is the start of every rung, so all rungs drain
// the same packing from the same instant. Each rung is the scene loaded with its own overrides
// (a rung the validation refuses is reported as not available and the others go on), constructed
// from that checkpoint, and drained for --drain seconds, sampling the spacetime field at the
// reference's interval (in seconds; whole steps of the rung's dt). The rungs are interleaved: each
// takes the next 0.025 s of simulated time in turn, so a change in the machine's load falls on all
// of them alike. Speed-up = reference stepping wall time / rung stepping wall time, both measured
// in this invocation, as the median over the windows of the per-window ratio (and the ratio of the totals).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <fstream>
#include <iostream>

#include "app/accuracy/accuracy_drain.h"
#include "app/accuracy/accuracy_plot.h"
#include "app/accuracy/accuracy_report.h"
#include "app/accuracy/accuracy_rungs.h"
#include "app/commands.h"
#include "app/output_dir.h"
#include "app/packing_cache.h"
#include "app/sampling.h"
#include "app/scene_file.h"

namespace silo::app {
namespace {

constexpr double kInterleaveWindow_s = 0.025;  // simulated time each rung takes in its turn (whole sample intervals)

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The reference's checkpoint with one particle (the middle one in tag order) moved by kReplicaShift_m along x.
sim::Checkpoint perturbed(sim::Checkpoint cp) {
  if (!cp.x.empty()) cp.x[cp.x.size() / 2] += kReplicaShift_m;
  return cp;
}

}  // namespace

int accuracy_command(const GlobalOptions& g, const AccuracyOptions& o) {
  const std::vector<Rung> rungs = select_rungs(o.rungs);
  const Scene ref_scene = load_scene(o.scene, concat(o.sets, reference_sets()));
  const double drain_s = o.drain_s >= 0 ? o.drain_s : ref_scene.sim.drain_time_s;
  if (!(drain_s > 0)) throw std::invalid_argument("--drain: the drain must be longer than 0 s");
  OutputDir out(o.out.empty() ? "runs/accuracy-" + ref_scene.name : o.out);
  Progress progress(g.quiet);

  // The shared start: the reference settled and opened, clock at zero.
  sim::Checkpoint start;
  {
    Prepared prep = prepare_settled(ref_scene.sim, progress, !g.no_cache);
    start = prep.engine->checkpoint();
    progress.message(std::string("accuracy: settled packing ") + (prep.from_cache ? "from the cache" : "settled afresh") + ", " +
                     std::to_string(prep.engine->particle_count()) + " particles");
  }

  AccuracyResult result;
  result.scene_name = ref_scene.name;
  result.scene_source = ref_scene.source;
  result.user_sets = o.sets;
  result.particles = start.tag.size();
  result.drain_s = drain_s;
  result.sample_interval_s = sample_every_steps(ref_scene) * ref_scene.sim.dt_s;
  result.out_dir = out.path();

  // Every rung's engine from the shared start; a rung the validation or the engine refuses is reported.
  struct Slot {
    RungResult result;
    std::unique_ptr<Drain> drain;
  };
  std::vector<Slot> slots;
  for (const Rung& rung : rungs) {
    Slot slot;
    slot.result.rung = rung;
    slot.result.overrides = full_overrides(rung);
    try {
      Scene scene = load_scene(o.scene, concat(o.sets, slot.result.overrides));
      scene.sim.drain_time_s = drain_s;
      const DrainSettings settings{drain_s, result.sample_interval_s, rung.name};
      slot.drain = std::make_unique<Drain>(scene, rung.perturbed_start ? perturbed(start) : start, settings, progress);
    } catch (const std::exception& e) {
      slot.result.unavailable_reason = e.what();
      if (slots.empty()) throw std::runtime_error("the reference is not available: " + slot.result.unavailable_reason);
      progress.message("accuracy: " + rung.name + ": not available: " + slot.result.unavailable_reason);
    }
    slots.push_back(std::move(slot));
  }

  // Interleaved drains: window by window of simulated time, each rung in turn (the first one rotating).
  const double window_s = result.sample_interval_s * std::max(1.0, std::round(kInterleaveWindow_s / result.sample_interval_s));
  using Clock = std::chrono::steady_clock;
  const double ref_dt_s = ref_scene.sim.dt_s;
  const auto wall0 = Clock::now();
  for (int w = 0;; ++w) {
    const double until_s = std::min(drain_s, (w + 1) * window_s);
    bool any = false;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      Slot& slot = slots[(k + static_cast<std::size_t>(w)) % slots.size()];
      if (!slot.drain || slot.drain->done()) continue;
      slot.drain->advance(until_s);
      any = true;
    }
    if (!any) break;
    char extra[96];
    std::snprintf(extra, sizeof extra, "%zu rungs, reference: %zu particles left", slots.size(), slots.front().drain->particle_count());
    const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
    progress.update("drain", until_s, drain_s, wall > 0 ? until_s / ref_dt_s / wall : 0, extra);  // reference steps per wall second
    if (until_s >= drain_s) break;
  }
  progress.finish();

  for (Slot& slot : slots) {
    RungResult& x = slot.result;
    if (slot.drain) {
      x.run = slot.drain->finish();
      slot.drain.reset();
      if (x.run.error.empty()) x.available = true;
      else x.unavailable_reason = "the drain failed after " + std::to_string(x.run.steps) + " steps: " + x.run.error;
    }
    if (result.rungs.empty() && !x.available) throw std::runtime_error("the reference failed: " + x.unavailable_reason);
    if (x.available) {
      const DrainRun& ref = result.rungs.empty() ? x.run : result.rungs.front().run;
      // speed-up = reference stepping wall time / rung stepping wall time: the median of the windows' ratios,
      // and the ratio of the totals (which one stalled window of either rung can move by tens of %)
      x.speedup = window_median_speedup(ref, x.run);
      x.speedup_total = x.run.wall_s > 0 ? ref.wall_s / x.run.wall_s : analysis::kNaN;
      x.particle_steps_per_s = x.run.wall_s > 0 ? x.run.particle_steps / x.run.wall_s : analysis::kNaN;
      x.errors = compare(x.run.measures, ref.measures);
      char line[200];
      std::snprintf(line, sizeof line, "accuracy: %s: dt %.3g s, %lld steps in %.2f s of stepping (speed-up %.3g)", x.rung.name.c_str(),
                    x.run.dt_s, static_cast<long long>(x.run.steps), x.run.wall_s, x.speedup);
      progress.message(line);
    } else if (!x.unavailable_reason.empty() && slot.result.run.steps > 0) {
      progress.message("accuracy: " + x.rung.name + ": " + x.unavailable_reason);
    }
    result.rungs.push_back(std::move(x));
  }

  const nlohmann::json j = to_json(result);
  std::ofstream(out.temp_path("accuracy.json")) << j.dump(2) << "\n";
  std::string png_error;
  const bool png = write_accuracy_png(out.temp_path("accuracy.png"), result, &png_error);
  if (!png) progress.message("warning: accuracy.png not written: " + png_error);
  out.commit_all();
  if (o.json) {
    std::cout << j.dump(2) << std::endl;
  } else {
    print_report(result, stdout);
    std::printf("\nwrote %s/accuracy.json%s\n", out.path().c_str(), png ? (" and " + out.path() + "/accuracy.png").c_str() : "");
  }
  return 0;
}

}  // namespace silo::app
