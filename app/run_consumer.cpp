#include "app/run_consumer.h"

#include "app/sampling.h"

namespace silo::app {

RunConsumer::RunConsumer(const Scene& scene, std::vector<double> heights_m)
    : tracker_(std::move(heights_m), tracker_config(scene)) {}

void RunConsumer::consume(const Frame& f) {
  for (const auto& c : f.columns) tracker_.add_column(c);
  for (const auto& e : f.exits) exit_times_s_.push_back(e.time_s);
  if (f.draw) ++frames_drawn_;
  for (auto& s : sinks_) s->consume(f, tracker_);
}

void RunConsumer::replay(const Frame& f) {
  for (const auto& c : f.columns) tracker_.add_column(c);
  for (const auto& e : f.exits) exit_times_s_.push_back(e.time_s);
  for (auto& s : sinks_) s->replay(f);
}

analysis::WaveReport RunConsumer::finish() {
  analysis::WaveReport r = tracker_.report();
  for (auto& s : sinks_) s->finish(r);
  return r;
}

}  // namespace silo::app
