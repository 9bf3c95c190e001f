#include "app/accuracy/accuracy_drain.h"

#include <chrono>
#include <cmath>

#include "analysis/packing.h"
#include "analysis/wave_tracker.h"
#include "app/sampling.h"
#include "sim/engine.h"

namespace silo::app {
namespace {

using Clock = std::chrono::steady_clock;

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

}  // namespace

Drain::Drain(const Scene& scene, const sim::Checkpoint& start, const DrainSettings& s, Progress& progress)
    : scene_(scene),
      s_(s),
      e_(std::make_unique<sim::Engine>(scene.sim, start)),
      sampler_(scene.sim.height_m, scene.output.bin_height_m, scene.sim.width_m, scene.sim.depth_m) {
  e_->on_warning = [&progress, label = s.label](const std::string& w) { progress.message(label + ": warning: " + w); };
  run_.dt_s = scene.sim.dt_s;
  total_ = std::llround(s.drain_s / run_.dt_s);
  run_.sample_every_steps = std::max(1, static_cast<int>(std::lround(s.sample_interval_s / run_.dt_s)));
  sample();
}

Drain::~Drain() = default;

double Drain::time_s() const { return e_->time_s(); }
std::size_t Drain::particle_count() const { return e_->particle_count(); }

void Drain::sample() {
  const sim::Particles& p = e_->particles();
  sampler_.sample(e_->time_s(), p.y, p.vy, p.radius);
  for (auto& c : sampler_.take_new_columns()) columns_.push_back(std::move(c));
}

void Drain::advance(double until_s) {
  const std::int64_t until =
      until_s >= s_.drain_s ? total_ : std::min(total_, static_cast<std::int64_t>(std::floor(until_s / run_.dt_s + 1e-9)));
  const int every = run_.sample_every_steps;
  auto phi_step = [&](int k) { return total_ * k / kPhiSnapshots; };
  const double wall_before = run_.wall_s;
  try {
    while (step_ < until && run_.error.empty()) {
      // To the next sample or φ snapshot, whichever comes first.
      std::int64_t target = std::min(until, (step_ / every + 1) * every);
      if (next_phi_ <= kPhiSnapshots) target = std::min(target, phi_step(next_phi_));
      const int n = static_cast<int>(target - step_);
      run_.particle_steps += static_cast<double>(e_->particle_count()) * n;
      const auto t0 = Clock::now();
      e_->step(n);
      run_.wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
      step_ = target;
      if (step_ % every == 0 || step_ == total_) sample();
      while (next_phi_ <= kPhiSnapshots && step_ >= phi_step(next_phi_)) {
        const analysis::PackingStats ps = analysis::measure_packing(e_->snapshot(), scene_.sim);
        if (ps.bulk.valid && std::isfinite(ps.bulk.phi)) phi_.push_back(ps.bulk.phi);
        ++next_phi_;
      }
    }
  } catch (const sim::SimError& err) {
    run_.error = err.what();
  }
  run_.window_wall_s.push_back(run_.wall_s - wall_before);
}

DrainRun Drain::finish() {
  run_.steps = step_;
  run_.discharged = static_cast<std::int64_t>(e_->exits().size());
  run_.max_overlap_ratio = e_->max_overlap_seen();
  std::vector<double> exit_times;
  for (const auto& x : e_->exits()) exit_times.push_back(x.time_s);
  run_.measures.discharge = analysis::fit_discharge(exit_times, 0.0);  // t = 0 is the opening
  run_.measures.field = analysis::SpacetimeField::from_columns(sampler_.heights_m(), columns_);
  run_.measures.waves = analysis::analyze_spacetime(run_.measures.field, tracker_config(scene_));
  run_.measures.bulk_phi = mean_of(phi_);
  return run_;
}

}  // namespace silo::app
