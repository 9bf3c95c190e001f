#include "app/accuracy/accuracy_drain.h"

#include <cmath>

#include "analysis/packing.h"
#include "analysis/wave_tracker.h"
#include "app/sampling.h"
#include "sim/engine.h"

namespace silo::app {
namespace {

// Mean ± standard error of the values: σ / sqrt(n), NaN with one value.
analysis::Measured mean_of(const std::vector<double>& v) {
  if (v.empty()) return analysis::Measured::unresolved("no snapshot had a valid bulk region");
  double sum = 0;
  for (double x : v) sum += x;
  const double n = static_cast<double>(v.size()), mean = sum / n;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return analysis::Measured::of(mean, v.size() > 1 ? std::sqrt(ss / (n - 1) / n) : analysis::kNaN);
}

// A sample every sample_interval_s (in whole steps of the rung's dt) and at the end; a data frame
// with each one (the columns); φ at k/kPhiSnapshots of the drain.
RunSchedule drain_schedule(const Scene& scene, const DrainSettings& s) {
  RunSchedule r;
  r.end_step = std::llround(s.drain_s / scene.sim.dt_s);
  r.sample_every = std::max(1, static_cast<int>(std::lround(s.sample_interval_s / scene.sim.dt_s)));
  r.sample_at_start = true;
  r.sample_at_end = true;
  r.data_every = r.sample_every;
  for (int k = 1; k <= kPhiSnapshots; ++k) r.packing_steps.push_back(r.end_step * k / kPhiSnapshots);
  return r;
}

std::unique_ptr<sim::Engine> make_engine(const Scene& scene, const sim::Checkpoint& start, const std::string& label,
                                         Progress& progress) {
  auto e = std::make_unique<sim::Engine>(scene.sim, start);
  e->on_warning = [&progress, label](const std::string& w) { progress.message(label + ": warning: " + w); };
  return e;
}

}  // namespace

Drain::Drain(const Scene& scene, const sim::Checkpoint& start, const DrainSettings& s, Progress& progress)
    : scene_(scene), s_(s), run_(scene, make_engine(scene, start, s.label, progress), drain_schedule(scene, s)) {
  run_.add_feed([this](Frame f) {
    for (auto& c : f.columns) columns_.push_back(std::move(c));
  });
  run_.advance(0);  // the sample at the opening
}

Drain::~Drain() = default;

double Drain::time_s() const { return run_.engine().time_s(); }
std::size_t Drain::particle_count() const { return run_.engine().particle_count(); }

void Drain::advance(double until_s) {
  const std::int64_t total = run_.schedule().end_step;
  const std::int64_t until =
      until_s >= s_.drain_s ? total : std::min(total, static_cast<std::int64_t>(std::floor(until_s / scene_.sim.dt_s + 1e-9)));
  const double wall_before = run_.stepping_wall_s();
  run_.advance(until);
  window_wall_s_.push_back(run_.stepping_wall_s() - wall_before);
}

DrainRun Drain::finish() {
  const sim::Engine& e = run_.engine();
  DrainRun out;
  out.dt_s = scene_.sim.dt_s;
  out.steps = e.step_count();
  out.sample_every_steps = run_.schedule().sample_every;
  out.wall_s = run_.stepping_wall_s();
  out.window_wall_s = window_wall_s_;
  out.particle_steps = run_.particle_steps();
  out.discharged = static_cast<std::int64_t>(e.exits().size());
  out.max_overlap_ratio = e.max_overlap_seen();
  out.error = run_.error();
  std::vector<double> exit_times;
  for (const auto& x : e.exits()) exit_times.push_back(x.time_s);
  out.measures.discharge = analysis::fit_discharge(exit_times, 0.0);  // t = 0 is the opening
  out.measures.field = analysis::SpacetimeField::from_columns(run_.heights_m(), columns_);
  out.measures.waves = analysis::analyze_spacetime(out.measures.field, tracker_config(scene_));
  std::vector<double> phi;
  for (const auto& ps : run_.packings())
    if (ps.bulk.valid && std::isfinite(ps.bulk.phi)) phi.push_back(ps.bulk.phi);
  out.measures.bulk_phi = mean_of(phi);
  return out;
}

}  // namespace silo::app
