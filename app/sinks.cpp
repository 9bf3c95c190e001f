#include "app/sinks.h"

#include "app/render_output.h"

namespace silo::app {

RenderOutput* add_render_sink(RunConsumer& consumer, const Scene& scene, OutputDir& out, bool no_render, Progress& progress,
                              int first_frame_index) {
  if (no_render || !(scene.output.png || scene.output.movie)) return nullptr;
  try {
    auto r = std::make_unique<RenderOutput>(scene, out, consumer.trackers().flow.heights_m(), first_frame_index);
    RenderOutput* raw = r.get();
    consumer.add_sink(std::move(r));
    return raw;
  } catch (const std::exception& e) {
    progress.message(std::string("warning: rendering is off: ") + e.what());
    return nullptr;
  }
}

}  // namespace silo::app
