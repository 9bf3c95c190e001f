#include "render/scatter_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/image.h"
#include "render/offscreen_context.h"
#include "render/png_io.h"
#include "render/scene_drawer.h"

namespace silo::render {
namespace {

constexpr Rgb8 kInk{20, 20, 20};
constexpr Rgb8 kGrid{225, 225, 225};
constexpr Rgb8 kGuide{170, 170, 170};
constexpr Rgb8 kWhite{255, 255, 255};

void line(DrawList* d, double x0, double y0, double x1, double y1, Rgb8 c, int w = 1) { d->lines.push_back({x0, y0, x1, y1, c, w}); }

void text(DrawList* d, std::string s, double x, double y, double size, HAlign h, VAlign v, double angle = 0, bool bold = false) {
  add_text(d, std::move(s), x, y, size, h, v, angle, kInk, bold);
}

// A dashed horizontal line from x0 to x1 at y: dash px on, gap px off.
void dashed(DrawList* d, double x0, double x1, double y, Rgb8 c, double dash = 9, double gap = 5) {
  for (double x = x0; x < x1; x += dash + gap) line(d, x, y, std::min(x + dash, x1), y, c, 2);
}

// Paints a marker of half-size r centred at (cx, cy) on the canvas (pixel centres tested against the shape).
void marker(Canvas* c, double cx, double cy, double r, MarkerShape s, Rgb8 col) {
  const int i0 = static_cast<int>(std::floor(cx - r - 1)), i1 = static_cast<int>(std::ceil(cx + r + 1));
  const int j0 = static_cast<int>(std::floor(cy - r - 1)), j1 = static_cast<int>(std::ceil(cy + r + 1));
  for (int j = std::max(0, j0); j <= std::min(c->height - 1, j1); ++j)
    for (int i = std::max(0, i0); i <= std::min(c->width - 1, i1); ++i) {
      const double dx = i + 0.5 - cx, dy = j + 0.5 - cy;
      bool in = false;
      switch (s) {
        case MarkerShape::Circle: in = dx * dx + dy * dy <= r * r; break;
        case MarkerShape::Square: in = std::abs(dx) <= 0.85 * r && std::abs(dy) <= 0.85 * r; break;
        case MarkerShape::Diamond: in = std::abs(dx) + std::abs(dy) <= 1.25 * r; break;
        // Pointing up: base at cy − r, apex at cy + r.
        case MarkerShape::Triangle: in = dy >= -r && dy <= r && std::abs(dx) <= 0.6 * (r - dy); break;
        case MarkerShape::Cross:
          in = std::max(std::abs(dx), std::abs(dy)) <= r && std::abs(std::abs(dx) - std::abs(dy)) <= 1.3;
          break;
      }
      if (in) c->set(i, j, col);
    }
}

// 1, 2, 5 × 10^k inside [lo, hi] (log10 bounds); only decades when the range spans more than 3 of them.
std::vector<double> log_ticks(double log_lo, double log_hi) {
  std::vector<double> t;
  const bool decades_only = log_hi - log_lo > 3;
  for (int k = static_cast<int>(std::floor(log_lo)); k <= static_cast<int>(std::ceil(log_hi)); ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      if (decades_only && m != 1.0) continue;
      const double v = m * std::pow(10.0, k), lv = std::log10(v);
      if (lv >= log_lo - 1e-9 && lv <= log_hi + 1e-9) t.push_back(v);
    }
  return t;
}

std::string tick_text(double v, bool percent) {
  char b[32];
  if (percent) {
    const double p = 100 * v;
    std::snprintf(b, sizeof b, p >= 1 ? "%.0f%%" : "%.2g%%", p);
  } else {
    std::snprintf(b, sizeof b, "%g", v);
  }
  return b;
}

}  // namespace

double LogLogFrame::px_x(double x) const { return area.x0 + (std::log10(x) - log_x0) / (log_x1 - log_x0) * area.w(); }

double LogLogFrame::px_y(double y) const {
  if (!(y > 0)) return area.y0;
  return area.y0 + (std::log10(y) - log_y0) / (log_y1 - log_y0) * area.h();
}

LogLogFrame build_log_log_plot(const LogLogPlot& p, int W, int H, DrawList* d) {
  d->canvas.reset(W, H, kWhite);
  d->clear_overlays();
  const double fp = std::clamp(0.02 * H, 10.0, 24.0);  // font size, px

  // Data ranges (log10): x over points and guides, ×/÷ 1.25 of margin; y over positive points and bounds,
  // widened to whole decades, at least one.
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  auto take_x = [&](double x) {
    if (std::isfinite(x) && x > 0) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
  };
  auto take_y = [&](double y) {
    if (std::isfinite(y) && y > 0) ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  };
  for (const auto& s : p.series) {
    for (const auto& q : s.points)
      if (std::isfinite(q.y)) take_x(q.x), take_y(q.y);
    take_y(s.bound_y);
  }
  for (const auto& g : p.guides) take_x(g.x);
  if (!std::isfinite(xmin)) xmin = 1, xmax = 1;
  if (!std::isfinite(ymin)) ymin = 0.01, ymax = 0.1;
  LogLogFrame f;
  f.log_x0 = std::log10(xmin / 1.25);
  f.log_x1 = std::log10(xmax * 1.25);
  if (f.log_x1 - f.log_x0 < 0.5) {  // at least half a decade, centred
    const double c = 0.5 * (f.log_x0 + f.log_x1);
    f.log_x0 = c - 0.25, f.log_x1 = c + 0.25;
  }
  // Zeros sit on the bottom axis: keep a decade of room below the smallest positive value when there are any.
  bool zeros = false;
  for (const auto& s : p.series)
    for (const auto& q : s.points) zeros = zeros || (std::isfinite(q.x) && q.x > 0 && std::isfinite(q.y) && q.y <= 0);
  f.log_y0 = std::floor(std::log10(ymin)) - (zeros ? 1 : 0);
  f.log_y1 = std::max(f.log_y0 + 1, std::ceil(std::log10(ymax)));

  // Guide labels above the plot, in rows so that neighbours do not overlap (width ≈ 0.6 fp per character).
  std::vector<std::pair<double, const PlotGuide*>> guides;
  const int legend_w = static_cast<int>(15 * fp);
  f.area = {static_cast<int>(5.5 * fp), static_cast<int>(4.8 * fp), W - legend_w, 0};
  auto px_x_tmp = [&](double x) { return f.area.x0 + (std::log10(x) - f.log_x0) / (f.log_x1 - f.log_x0) * f.area.w(); };
  for (const auto& g : p.guides)
    if (std::isfinite(g.x) && g.x > 0) guides.push_back({px_x_tmp(g.x), &g});
  std::sort(guides.begin(), guides.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> row_end;  // right end of the last label in each row
  std::vector<int> guide_row;
  for (const auto& [x, g] : guides) {
    const double half = 0.3 * fp * static_cast<double>(g->label.size()) + 0.5 * fp;
    std::size_t r = 0;
    while (r < row_end.size() && row_end[r] > x - half) ++r;
    if (r == row_end.size()) row_end.push_back(0);
    row_end[r] = x + half;
    guide_row.push_back(static_cast<int>(r));
  }
  const int rows = static_cast<int>(row_end.size());
  f.area.y1 = H - static_cast<int>(2.6 * fp + rows * 1.4 * fp + 0.6 * fp);

  // Title, grid, axes, ticks.
  text(d, p.title, 0.5 * (f.area.x0 + f.area.x1), H - 0.7 * fp, 1.15 * fp, HAlign::Center, VAlign::Top, 0, true);
  for (double v : log_ticks(f.log_y0, f.log_y1)) {
    const double y = f.px_y(v);
    line(d, f.area.x0, y, f.area.x1, y, kGrid);
    line(d, f.area.x0 - 0.35 * fp, y, f.area.x0, y, kInk);
    text(d, tick_text(v, p.y_as_percent), f.area.x0 - 0.5 * fp, y, 0.85 * fp, HAlign::Right, VAlign::Center);
  }
  for (double v : log_ticks(f.log_x0, f.log_x1)) {
    const double x = f.px_x(v);
    line(d, x, f.area.y0, x, f.area.y1, kGrid);
    line(d, x, f.area.y0 - 0.35 * fp, x, f.area.y0, kInk);
    text(d, tick_text(v, false), x, f.area.y0 - 0.5 * fp, 0.85 * fp, HAlign::Center, VAlign::Top);
  }
  text(d, p.x_label, 0.5 * (f.area.x0 + f.area.x1), f.area.y0 - 1.9 * fp, fp, HAlign::Center, VAlign::Top);
  text(d, p.y_label, 1.0 * fp, 0.5 * (f.area.y0 + f.area.y1), fp, HAlign::Center, VAlign::Center, 90);
  if (!p.note.empty()) text(d, p.note, f.area.x0, 0.4 * fp, 0.8 * fp, HAlign::Left, VAlign::Bottom);

  // Guides: a thin line through the plot, the label above it in its row.
  for (std::size_t k = 0; k < guides.size(); ++k) {
    const double x = guides[k].first;
    line(d, x, f.area.y0, x, f.area.y1, kGuide);
    const double y = f.area.y1 + 0.5 * fp + guide_row[k] * 1.4 * fp;
    text(d, guides[k].second->label, x, y, 0.85 * fp, HAlign::Center, VAlign::Bottom);
  }

  // Bounds (dashed, in the series' colour) with their labels at the right end, inside the plot.
  for (const auto& s : p.series) {
    if (!(s.bound_y > 0)) continue;
    const double y = f.px_y(s.bound_y);
    dashed(d, f.area.x0, f.area.x1, y, s.color);
    text(d, s.bound_label, f.area.x1 - 0.3 * fp, y + 0.2 * fp, 0.8 * fp, HAlign::Right, VAlign::Bottom);
  }

  // Markers, each series nudged sideways a little so that equal values stay visible.
  const double r = 0.38 * fp;
  const int n = static_cast<int>(p.series.size());
  for (int k = 0; k < n; ++k) {
    const auto& s = p.series[k];
    const double nudge = (k - 0.5 * (n - 1)) * 0.55 * r;
    for (const auto& q : s.points) {
      if (!std::isfinite(q.x) || !(q.x > 0) || !std::isfinite(q.y)) continue;
      marker(&d->canvas, f.px_x(q.x) + nudge, f.px_y(q.y), r, s.shape, s.color);
    }
  }

  // Frame of the plot area.
  line(d, f.area.x0, f.area.y0, f.area.x1, f.area.y0, kInk);
  line(d, f.area.x1, f.area.y0, f.area.x1, f.area.y1, kInk);
  line(d, f.area.x1, f.area.y1, f.area.x0, f.area.y1, kInk);
  line(d, f.area.x0, f.area.y1, f.area.x0, f.area.y0, kInk);

  // Legend to the right: marker and label per series.
  const double lx = f.area.x1 + 1.2 * fp;
  double ly = f.area.y1 - 0.8 * fp;
  for (const auto& s : p.series) {
    marker(&d->canvas, lx + r, ly, r, s.shape, s.color);
    text(d, s.label, lx + 2 * r + 0.6 * fp, ly, 0.9 * fp, HAlign::Left, VAlign::Center);
    ly -= 1.6 * fp;
  }
  return f;
}

bool write_log_log_png(const std::string& path, const LogLogPlot& p, int W, int H, std::string* error) {
  try {
    OffscreenContext ctx(W, H);
    RgbImage img;
    {
      SceneDrawer drawer(ctx.renderer());
      drawer.set_canvas_in_scene(false);  // GL draws lines and text; the canvas is composited on the CPU
      DrawList d;
      build_log_log_plot(p, W, H, &d);
      drawer.draw(d);
      ctx.render();
      ctx.composite_over(d.canvas.rgb.data(), &img);
    }
    return write_png(path, img, error);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

}  // namespace silo::render
