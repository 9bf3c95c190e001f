#include "app/run/in_situ_run.h"

#include <algorithm>
#include <chrono>

#include "sim/engine.h"

namespace silo::app {
namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

InSituRun::InSituRun(const Scene& scene, std::unique_ptr<sim::Engine> engine, RunSchedule schedule)
    : cfg_(scene.sim),
      engine_(std::move(engine)),
      schedule_(std::move(schedule)),
      sampler_(scene.sim.height_m, scene.output.bin_height_m, scene.sim.width_m, scene.sim.depth_m) {
  schedule_.sample_every = std::max(1, schedule_.sample_every);
  // A hopper's wedge closes part of the lowest bins: φ there is that of the open part (the mean open
  // width over 16 heights in each bin; the flat silo's bins are whole, and φ is left as it is).
  const sim::WallList& walls = engine_->walls();
  if (walls.has_hopper()) {
    std::vector<double> open(sampler_.n_bins());
    const double h = sampler_.bin_height_m();
    for (std::size_t j = 0; j < open.size(); ++j) {
      double sum = 0;
      for (int k = 0; k < 16; ++k) sum += walls.open_width_m((static_cast<double>(j) + (k + 0.5) / 16.0) * h);
      open[j] = sum / 16.0 / scene.sim.width_m;
    }
    sampler_.set_open_width_fractions(std::move(open));
  }
  first_step_ = engine_->step_count();
  exits_published_ = engine_->exits().size();
  const auto& draws = schedule_.draw_steps;
  // A resumed run does not draw the frame at its first step again: that one was stored with the
  // checkpoint it resumes from (it was published twice, bench/soak.sh).
  const bool resumed = !schedule_.sample_at_start;
  while (next_draw_ < draws.size() && (draws[next_draw_] < first_step_ || (resumed && draws[next_draw_] == first_step_)))
    ++next_draw_;
  const auto& packings = schedule_.packing_steps;
  while (next_packing_ < packings.size() && packings[next_packing_] < first_step_) ++next_packing_;
}

InSituRun::~InSituRun() = default;

std::int64_t InSituRun::step() const { return engine_->step_count(); }

void InSituRun::advance(std::int64_t until_step) {
  if (finished_) return;
  try {
    if (!started_) {
      started_ = true;
      at_point(/*start=*/true);
    }
    const std::int64_t until = std::min(until_step, schedule_.end_step);
    while (!finished_ && step() < until) {
      const std::int64_t target = next_target(until);
      const int n = static_cast<int>(target - step());
      particle_steps_ += static_cast<double>(engine_->particle_count()) * n;
      const auto t0 = Clock::now();
      engine_->step(n);
      stepping_wall_s_ += seconds_since(t0);
      at_point(/*start=*/false);
      if (after_chunk) after_chunk(*this);
    }
  } catch (const sim::SimError& err) {
    error_ = err.what();
    end_with_final_frame(/*draw=*/true);  // keep the state at the failure
  }
}

// The nearest event after the current step, or until.
std::int64_t InSituRun::next_target(std::int64_t until) const {
  const std::int64_t s = step();
  auto next_multiple = [s](std::int64_t every, std::int64_t origin) { return origin + ((s - origin) / every + 1) * every; };
  std::int64_t t = std::min(until, next_multiple(schedule_.sample_every, schedule_.sample_origin));
  if (next_draw_ < schedule_.draw_steps.size()) t = std::min(t, schedule_.draw_steps[next_draw_]);
  if (schedule_.data_every > 0) t = std::min(t, next_multiple(schedule_.data_every, 0));
  if (schedule_.checkpoint_every > 0) t = std::min(t, next_multiple(schedule_.checkpoint_every, 0));
  if (next_packing_ < schedule_.packing_steps.size()) t = std::min(t, schedule_.packing_steps[next_packing_]);
  return t;
}

void InSituRun::at_point(bool start) {
  if (sample_due(start)) sample();
  const std::int64_t s = step();
  const bool stop = schedule_.stop && schedule_.stop();
  if (!stop) measure_packings();  // a stop cancels all that was due here but the sample
  if (s >= schedule_.end_step || stop) {
    stopped_ = stop;
    const auto& draws = schedule_.draw_steps;
    end_with_final_frame((next_draw_ < draws.size() && draws[next_draw_] <= s) || stop);
    return;
  }
  const bool draw = next_draw_ < schedule_.draw_steps.size() && schedule_.draw_steps[next_draw_] == s;
  if (draw) ++next_draw_;
  const bool data = schedule_.data_every > 0 && s % schedule_.data_every == 0;
  const bool checkpoint = schedule_.checkpoint_every > 0 && s > first_step_ && s % schedule_.checkpoint_every == 0;
  if (draw || data || checkpoint) publish(draw, /*final=*/false);
}

bool InSituRun::sample_due(bool start) const {
  if (start) return schedule_.sample_at_start;
  const std::int64_t s = step();
  return (s - schedule_.sample_origin) % schedule_.sample_every == 0 || (schedule_.sample_at_end && s == schedule_.end_step);
}

void InSituRun::sample() {
  const auto t0 = Clock::now();
  const sim::Particles& p = engine_->particles();
  sampler_.sample(engine_->time_s(), p.y, p.vy, p.radius);
  sampling_wall_s_ += seconds_since(t0);
}

void InSituRun::measure_packings() {
  const auto& steps = schedule_.packing_steps;
  while (next_packing_ < steps.size() && step() >= steps[next_packing_]) {
    packings_.push_back(analysis::measure_packing(engine_->snapshot(), cfg_));
    ++next_packing_;
  }
}

void InSituRun::publish(bool draw, bool final) {
  if (feeds_.empty()) return;
  const sim::Engine& e = *engine_;
  const std::int64_t s = e.step_count(), every = schedule_.checkpoint_every;
  Frame f;
  if (every > 0 && (final || (s > first_step_ && s % every == 0))) f.checkpoint = std::make_shared<const sim::Checkpoint>(e.checkpoint());
  f.time_s = e.time_s();
  f.step = s;
  f.draw = draw;
  f.final = final;
  if (draw) f.snapshot = std::make_shared<const sim::Snapshot>(e.snapshot());
  f.columns = sampler_.take_new_columns();
  f.exits.assign(e.exits().begin() + static_cast<std::ptrdiff_t>(exits_published_), e.exits().end());
  exits_published_ = e.exits().size();
  f.discharged = static_cast<std::int64_t>(e.exits().size());
  f.particles_left = static_cast<std::int64_t>(e.particle_count());
  for (std::size_t k = 0; k + 1 < feeds_.size(); ++k) feeds_[k](f);
  feeds_.back()(std::move(f));
}

void InSituRun::end_with_final_frame(bool draw) {
  finished_ = true;
  publish(draw, /*final=*/true);
}

}  // namespace silo::app
