#include "app/accuracy/accuracy_plot.h"

#include <cmath>
#include <cstdio>

namespace silo::app {
namespace {

struct Style {
  render::Rgb8 color;
  render::MarkerShape shape;
};

// One style per metric, in kAllowedErrors order.
constexpr Style kStyles[kMetricCount] = {
    {{59, 76, 192}, render::MarkerShape::Circle},    // discharge rate
    {{180, 4, 38}, render::MarkerShape::Square},     // wave speed
    {{30, 140, 60}, render::MarkerShape::Diamond},   // wave frequency
    {{225, 130, 0}, render::MarkerShape::Triangle},  // bulk φ
    {{110, 60, 160}, render::MarkerShape::Cross},    // spacetime L2
};

}  // namespace

render::LogLogPlot accuracy_plot(const AccuracyResult& r) {
  render::LogLogPlot p;
  char title[200];
  std::snprintf(title, sizeof title, "silo accuracy: %s, %zu particles, %.3g s of drain", r.scene_name.c_str(), r.particles, r.drain_s);
  p.title = title;
  p.x_label = "speed-up over the reference (wall time ratio)";
  p.y_label = "relative error";
  p.note = "dashed: allowed error; an error of 0 sits on the bottom axis; unresolved errors are not drawn";
  for (const auto& a : kAllowedErrors) {
    const int i = static_cast<int>(a.metric);
    render::PlotSeries s;
    s.label = a.label;
    s.color = kStyles[i].color;
    s.shape = kStyles[i].shape;
    if (std::isfinite(a.allowed_relative_error)) {
      s.bound_y = a.allowed_relative_error;
      char b[64];
      std::snprintf(b, sizeof b, "%s %.3g%%", a.label, 100 * a.allowed_relative_error);
      s.bound_label = b;
    }
    for (const auto& x : r.rungs) {
      if (!x.available || !std::isfinite(x.speedup)) continue;
      const RelativeError& e = x.errors.metric[i];
      if (e.resolved) s.points.push_back({x.speedup, e.value});
    }
    p.series.push_back(std::move(s));
  }
  for (const auto& x : r.rungs)
    if (x.available && std::isfinite(x.speedup)) p.guides.push_back({x.speedup, x.rung.name});
  return p;
}

bool write_accuracy_png(const std::string& path, const AccuracyResult& r, std::string* error) {
  return render::write_log_log_png(path, accuracy_plot(r), 1100, 700, error);
}

}  // namespace silo::app
