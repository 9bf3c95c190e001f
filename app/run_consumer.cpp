#include "app/run_consumer.h"

#include "app/sampling.h"

namespace silo::app {

RunConsumer::RunConsumer(const Scene& scene, std::vector<double> heights_m, double opening_time_s)
    : flow_(heights_m, flow_wave_config(scene, opening_time_s)),
      static_front_(std::move(heights_m), static_front_config(scene, opening_time_s)) {}

void RunConsumer::add_columns(const Frame& f) {
  for (const auto& c : f.columns) {
    flow_.add_column(c);
    static_front_.add_column(c);
  }
  for (const auto& e : f.exits) exit_times_s_.push_back(e.time_s);
}

void RunConsumer::consume(const Frame& f) {
  add_columns(f);
  if (f.draw) ++frames_drawn_;
  for (auto& s : sinks_) s->consume(f, trackers());
}

void RunConsumer::replay(const Frame& f) {
  add_columns(f);
  for (auto& s : sinks_) s->replay(f);
}

analysis::RunWaves RunConsumer::finish() {
  const analysis::RunWaves r = trackers().report();
  for (auto& s : sinks_) s->finish(r);
  return r;
}

}  // namespace silo::app
