// silo render RUN.h5 --out DIR: the stored frames drawn again (PNG, movie, spacetime image), no
// simulation. The spacetime panel of each frame shows the stored columns up to that frame's time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "analysis/derived.h"
#include "app/commands.h"
#include "app/output_dir.h"
#include "app/render_output.h"
#include "app/scene_file.h"
#include "app/store/analysis_bridge.h"
#include "app/store/store_reader.h"
#include "app/store_output.h"
#include "render/run_sink.h"

namespace silo::app {

int render_command(const GlobalOptions& g, const std::string& file, const std::string& out_dir) {
  store::StoreReader reader(file);
  if (!reader.written_by_silo()) throw std::runtime_error(file + ": not a silo run file (no /scene written by silo); nothing to render");
  const Scene scene = scene_from_attributes(reader.read_scene_attributes(), file);
  const auto frames = reader.list_frames();
  if (frames.empty()) throw std::runtime_error(file + ": holds no frames (/frames is empty; was output.store_frames off?)");
  const analysis::SpacetimeField field = store::to_field(reader.read_spacetime());
  OutputDir out(out_dir);
  render::RunRenderSink sink(out.path(), render_options(scene));
  const double vy = vy_range_m_per_s(scene);
  render::FrameLabels labels = scene_labels(scene);
  // Every stored front of both kinds (flow waves "F", static front "S"), as finished fronts.
  std::vector<render::FrontMark> marks;
  auto add_marks = [&](const store::WavesRecord& w, const char* prefix) {
    for (const auto& f : w.fronts) {
      render::FrontMark m;
      m.id = static_cast<int>(f.id);
      m.tag_prefix = prefix;
      m.polarity = static_cast<int>(f.polarity);
      m.birth_time_s = f.birth_time_s;
      m.birth_height_m = f.birth_height_m;
      m.speed_m_per_s = f.speed_m_per_s;
      m.speed_err_m_per_s = f.speed_err_m_per_s;
      m.last_time_s = f.end_time_s;
      marks.push_back(m);
    }
  };
  if (auto waves = reader.read_waves(store::layout::kWaves)) {
    add_marks(*waves, "F");
    labels.speed_m_per_s = waves->summary.speed_m_per_s;
    labels.speed_err_m_per_s = waves->summary.speed_err_m_per_s;
    labels.frequency_hz = waves->summary.frequency_hz;
    labels.frequency_err_hz = waves->summary.frequency_err_hz;
  }
  if (auto waves = reader.read_waves(store::layout::kWavesStatic)) {
    add_marks(*waves, "S");
    // The opening front's speed from first arrivals, as the live frames show it.
    auto number = [&](const char* key) {
      const store::AttributeValue* v = store::find_attribute(waves->summary.extra, key);
      return v && std::holds_alternative<double>(*v) ? std::get<double>(*v) : std::nan("");
    };
    labels.static_speed_m_per_s = number("first_arrival_speed_m_per_s");
    labels.static_speed_err_m_per_s = number("first_arrival_speed_m_per_s_err");
  }
  const std::size_t nh = field.n_heights();
  for (const auto& info : frames) {
    render::FrameInput in = render::make_frame_input(reader.read_frame(info.index), scene.sim);
    in.time_s = info.time_s;
    in.vy_min_m_per_s = -vy;
    in.vy_max_m_per_s = vy;
    in.labels = labels;
    std::size_t k = 0;
    while (k < field.n_times() && field.time_s[k] <= info.time_s + 1e-12) ++k;
    in.spacetime.times_s.assign(field.time_s.begin(), field.time_s.begin() + static_cast<std::ptrdiff_t>(k));
    in.spacetime.heights_m = field.height_m;
    in.spacetime.vy_m_per_s.assign(field.vy_m_per_s.begin(), field.vy_m_per_s.begin() + static_cast<std::ptrdiff_t>(k * nh));
    in.spacetime.vmin_m_per_s = -vy;
    in.spacetime.vmax_m_per_s = vy;
    in.spacetime.t_axis_min_s = 0.0;
    in.spacetime.t_axis_max_s = scene.sim.drain_time_s;
    // The fronts as the run drew them: the frame's stored live fronts, and the run's fronts that had
    // finished by then. Files written before frames kept their live fronts: the fronts born before this
    // time, live while they lasted beyond it.
    if (const auto live = reader.read_frame_fronts(info.index)) {
      for (const store::WaveFrontRecord& f : *live) {
        render::FrontMark m;
        m.id = static_cast<int>(f.id);
        m.tag_prefix = f.kind == 0 ? "F" : "S";
        m.polarity = static_cast<int>(f.polarity);
        m.birth_time_s = f.birth_time_s;
        m.birth_height_m = f.birth_height_m;
        m.speed_m_per_s = f.speed_m_per_s;
        m.speed_err_m_per_s = f.speed_err_m_per_s;
        m.last_time_s = f.end_time_s;
        m.current_height_m = f.end_height_m;
        m.live = true;
        in.fronts.push_back(m);
      }
      for (const render::FrontMark& m : marks) {
        const bool is_live = std::any_of(in.fronts.begin(), in.fronts.end(), [&](const render::FrontMark& l) {
          return l.live && l.id == m.id && l.tag_prefix == m.tag_prefix;
        });
        if (!is_live && m.last_time_s <= info.time_s) in.fronts.push_back(m);
      }
    } else {
      for (render::FrontMark m : marks) {
        if (m.birth_time_s > info.time_s) continue;
        if (m.last_time_s > info.time_s) {
          m.live = true;
          m.last_time_s = info.time_s;
        }
        in.fronts.push_back(m);
      }
    }
    sink.add_frame(std::move(in));
  }
  render::SpacetimeField whole;
  whole.times_s = field.time_s;
  whole.heights_m = field.height_m;
  whole.vy_m_per_s = field.vy_m_per_s;
  whole.vmin_m_per_s = -vy;
  whole.vmax_m_per_s = vy;
  const bool ok = sink.finish(whole, marks, labels);
  if (!g.quiet) {
    const auto t = sink.timings();
    std::printf("silo render: %zu frames from %s -> %s/ (median draw %.1f ms, PNG %.1f ms)\n", frames.size(), file.c_str(),
                out.path().c_str(), t.draw_ms, t.png_ms);
  }
  if (!ok) {
    std::fprintf(stderr, "silo render: %s\n", sink.error().c_str());
    return 3;
  }
  return 0;
}

}  // namespace silo::app
