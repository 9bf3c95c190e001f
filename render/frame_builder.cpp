// Frame composition. Each annotate_* function adds the vector lines and text of one panel to a
// DrawList; the dense layers come from raster.h. All sizes scale with the base font (layout.font_px).
#include "render/frame_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "render/raster.h"
#include "render/text_format.h"

namespace silo::render {
namespace {

constexpr Rgb8 kInk{20, 20, 20};             // axes, text, live fronts
constexpr Rgb8 kDeadFront{110, 110, 110};    // fronts no longer tracked
constexpr Rgb8 kMarker{255, 205, 0};         // front height across the silo
constexpr Rgb8 kCursor{0, 110, 40};          // current time on the spacetime panel

// "#S3−": the report's prefix, the id and the polarity (built by appending: GCC 12 warns falsely on
// "#" + std::string, PR 105651).
std::string front_tag(const FrontMark& f) {
  std::string s = "#";
  s += f.tag_prefix;
  s += std::to_string(f.id);
  if (f.polarity != 0) s += f.polarity > 0 ? "+" : "\u2212";
  return s;
}

// Where a front is now: the end of its fitted line, at the frame time while it is live (the same
// point on the silo panel and on the spacetime panel).
double front_end_time(const FrontMark& f, double time_s) {
  return f.live && !std::isnan(time_s) ? std::max(f.last_time_s, time_s) : f.last_time_s;
}

// Labels placed so far on one panel, so that no label is drawn over another: a label's box is
// estimated from its length (glyphs ≈ 0.65 of the font size wide, plus the background's padding and
// the line height) and skipped if it meets a placed one.
struct LabelBoxes {
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  // True (and the box kept) if the box [x0, x1] × [y0, y1] is free.
  bool take(double x0, double y0, double x1, double y1) {
    for (const Box& b : placed)
      if (x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1) return false;
    placed.push_back({x0, y0, x1, y1});
    return true;
  }
};

double text_width_px(const std::string& s, double font_px) {
  std::size_t glyphs = 0;
  for (unsigned char c : s) glyphs += (c & 0xC0) != 0x80;  // UTF-8 lead bytes
  return 0.65 * font_px * static_cast<double>(glyphs) + 0.6 * font_px;
}

int thick(double fp) { return std::max(2, static_cast<int>(std::lround(fp / 10.0))); }

void add_line(DrawList* d, double x0, double y0, double x1, double y1, Rgb8 c, int w) {
  d->lines.push_back({x0, y0, x1, y1, c, w});
}


void add_frame(DrawList* d, const PixelRect& r, Rgb8 c, int w) {
  add_line(d, r.x0, r.y0, r.x1, r.y0, c, w);
  add_line(d, r.x1, r.y0, r.x1, r.y1, c, w);
  add_line(d, r.x1, r.y1, r.x0, r.y1, c, w);
  add_line(d, r.x0, r.y1, r.x0, r.y0, c, w);
}

// Liang-Barsky clip of the segment (x0,y0)-(x1,y1) to [xa,xb] x [ya,yb]; false if outside.
bool clip_segment(double* x0, double* y0, double* x1, double* y1, double xa, double xb, double ya, double yb) {
  const double dx = *x1 - *x0, dy = *y1 - *y0;
  double u0 = 0, u1 = 1;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {*x0 - xa, xb - *x0, *y0 - ya, yb - *y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
    } else {
      const double u = q[k] / p[k];
      if (p[k] < 0) u0 = std::max(u0, u);
      else u1 = std::min(u1, u);
    }
  }
  if (u0 > u1) return false;
  const double ax = *x0, ay = *y0;
  *x0 = ax + u0 * dx;
  *y0 = ay + u0 * dy;
  *x1 = ax + u1 * dx;
  *y1 = ay + u1 * dy;
  return true;
}

// Ticks at multiples of step inside [lo, hi].
std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> t;
  const long k0 = static_cast<long>(std::ceil(lo / step - 1e-9));
  for (long k = k0; k * step <= hi + 1e-9 * step && t.size() < 100; ++k) t.push_back(k * step);
  return t;
}

// A vertical colour bar: gradient, frame, ticks and labels on the right, rotated title.
void annotate_bar(const PixelRect& r, double vmin, double vmax, const std::string& title, double fp,
                  const ColorMap& cmap, DrawList* d) {
  if (r.empty()) return;
  draw_bar_gradient(r, cmap, &d->canvas);
  add_frame(d, r, kInk, 1);
  const double step = nice_step(vmax - vmin, std::max(2.0, r.h() / (4.0 * fp)));
  const int dec = step_decimals(step);
  const double tick = 0.35 * fp;
  for (double v : ticks(vmin, vmax, step)) {
    const double y = r.y0 + (v - vmin) / (vmax - vmin) * r.h();
    add_line(d, r.x1, y, r.x1 + tick, y, kInk, 1);
    add_text(d, format_fixed(v, dec), r.x1 + tick + 0.25 * fp, y, 0.85 * fp, HAlign::Left, VAlign::Center);
  }
  add_text(d, title, r.x1 + 3.4 * fp, 0.5 * (r.y0 + r.y1), 0.9 * fp, HAlign::Center, VAlign::Center, 90);
}

// Silo walls (floor with the outlet gap), strip frames, height ticks and front markers.
void annotate_silo(const FrameInput& in, const Layout& L, DrawList* d) {
  const SiloView& v = L.silo;
  const double fp = L.font_px, s = v.px_per_m;
  const int tw = thick(fp);
  const double half_gap = 0.5 * (in.width_m - in.outlet_width_m);
  for (std::size_t k = 0; k < v.strips.size(); ++k) {
    const SiloStrip& st = v.strips[k];
    const PixelRect& r = st.px;
    add_frame(d, r, {120, 120, 120}, 1);
    auto px = [&](double x_m) { return r.x0 + (x_m - v.window.x0_m) * s; };
    auto py = [&](double y_m) { return r.y0 + (y_m - st.y0_m) * s; };
    // The scene's walls; without them (a foreign frame) the flat silo: walls x = 0 and x = width over
    // y >= 0, and the floor y = 0 on both sides of the outlet.
    const std::vector<std::array<double, 4>> flat = {{0, 0, 0, in.height_m},
                                                     {in.width_m, 0, in.width_m, in.height_m},
                                                     {0, 0, half_gap, 0},
                                                     {in.width_m - half_gap, 0, in.width_m, 0}};
    for (const auto& g : in.wall_segments_m.empty() ? flat : in.wall_segments_m) {
      double x0 = px(g[0]), y0 = py(g[1]), x1 = px(g[2]), y1 = py(g[3]);
      if (clip_segment(&x0, &y0, &x1, &y1, r.x0, r.x1, r.y0, r.y1)) add_line(d, x0, y0, x1, y1, kInk, tw);
    }
    // Height ticks on the left of each strip.
    const double span = st.y1_m - st.y0_m;
    const double step = nice_step(span, std::max(2.0, r.h() / (3.0 * fp)));
    const int dec = step_decimals(step);
    for (double y : ticks(st.y0_m, st.y1_m, step)) {
      const double yp = py(y);
      if (yp < r.y0 + 0.45 * fp && k > 0 && y > st.y0_m + 1e-9) continue;
      add_line(d, r.x0 - 0.35 * fp, yp, r.x0, yp, kInk, 1);
      add_text(d, format_fixed(y, dec), r.x0 - 0.55 * fp, yp, 0.85 * fp, HAlign::Right, VAlign::Center);
    }
  }
  if (!v.strips.empty()) {
    const PixelRect& r0 = v.strips.front().px;
    add_text(d, "height (m)", r0.x0 - 0.3 * fp, r0.y1 + 0.35 * fp, 0.85 * fp, HAlign::Center, VAlign::Bottom);
  }
  // Live fronts at their height now (the end of the fitted line, as on the spacetime panel): ticks
  // outside both walls, a thin line across, the id where it does not cover another id.
  LabelBoxes boxes;
  for (const FrontMark& f : in.fronts) {
    if (!f.live) continue;
    const double h = f.height_at(front_end_time(f, in.time_s));
    const int k = v.strip_of(h);
    if (k < 0) continue;
    const PixelRect& r = v.strips[k].px;
    const double y = r.y0 + (h - v.strips[k].y0_m) * s;
    const double len = 0.7 * fp;
    add_line(d, r.x0 + 1, y, r.x1 - 1, y, kMarker, 1);
    add_line(d, r.x0 - len, y, r.x0, y, kMarker, tw + 1);
    add_line(d, r.x1, y, r.x1 + len, y, kMarker, tw + 1);
    // The id inside the strip at its right edge (right of the strip is the colour bar), on a box.
    const std::string tag = front_tag(f);
    const double lf = 0.85 * fp, x = r.x1 - 0.3 * fp, w = text_width_px(tag, lf);
    if (boxes.take(x - w, y - 0.8 * lf, x, y + 0.8 * lf))
      add_text(d, tag, x, y, lf, HAlign::Right, VAlign::Center, 0, kInk, true, true);
  }
}

// Axes, ticks, cursor, front lines and their labels of a spacetime panel.
void annotate_spacetime(const SpacetimeField& f, const std::vector<FrontMark>& fronts, double time_s,
                        const Layout& L, bool label_all, DrawList* d) {
  const SpacetimeView& v = L.spacetime;
  const PixelRect& r = v.px;
  const double fp = L.font_px;
  const int tw = thick(fp);
  if (f.times_s.empty())
    add_text(d, "spacetime: no data yet", 0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1), fp, HAlign::Center,
             VAlign::Center, 0, {110, 110, 110});
  // Cursor at the current time.
  if (!std::isnan(time_s) && time_s >= v.t0_s && time_s <= v.t1_s) {
    const double x = v.x_of(time_s);
    add_line(d, x, r.y0, x, r.y1, kCursor, tw);
  }
  // Fronts: fitted lines, clipped to the panel; live ones strong, finished ones grey (the whole-run
  // image draws every front strongly). At most kMaxFinishedLines finished fronts, the longest.
  constexpr std::size_t kMaxFinishedLines = 60;
  std::vector<const FrontMark*> shown;
  for (const FrontMark& fr : fronts) shown.push_back(&fr);
  auto span = [](const FrontMark* m) { return std::abs(m->speed_m_per_s * (m->last_time_s - m->birth_time_s)); };
  std::stable_sort(shown.begin(), shown.end(), [&](const FrontMark* a, const FrontMark* b) {
    if (a->live != b->live) return a->live;
    return span(a) > span(b);
  });
  std::size_t finished = 0;
  LabelBoxes boxes;
  for (const FrontMark* frp : shown) {
    const FrontMark& fr = *frp;
    if (!fr.live && !label_all && ++finished > kMaxFinishedLines) continue;
    double t0, h0, t1, h1;
    if (!front_segment(fr, time_s, v, &t0, &h0, &t1, &h1)) continue;
    const bool strong = fr.live || label_all;
    add_line(d, v.x_of(t0), v.y_of(h0), v.x_of(t1), v.y_of(h1), strong ? kInk : kDeadFront, strong ? tw : 1);
    if (!fr.live && !label_all) continue;  // finished fronts carry no label in a frame
    std::string s = front_tag(fr);
    if (fr.live) s += "  " + format_value_error(fr.speed_m_per_s, fr.speed_err_m_per_s, "m/s");
    const double lf = 0.8 * fp, w = text_width_px(s, lf);
    const double x = v.x_of(t1), y = std::min(v.y_of(h1) + 0.3 * fp, r.y1 - 1.0 * fp);
    const bool right_room = x + w + 0.3 * fp < r.x1;
    const double bx0 = right_room ? x + 0.3 * fp : x - 0.3 * fp - w;
    if (!boxes.take(bx0 - 0.3 * lf, y - 0.3 * lf, bx0 + w, y + 1.5 * lf)) continue;  // never over another label
    add_text(d, s, right_room ? x + 0.3 * fp : x - 0.3 * fp, y, lf, right_room ? HAlign::Left : HAlign::Right,
             VAlign::Bottom, 0, kInk, fr.live, true);
  }
  add_frame(d, r, kInk, 1);
  const double tick = 0.35 * fp;
  // Time axis.
  const double ts = nice_step(v.t1_s - v.t0_s, std::max(2.0, r.w() / (6.0 * fp)));
  for (double t : ticks(v.t0_s, v.t1_s, ts)) {
    const double x = v.x_of(t);
    add_line(d, x, r.y0 - tick, x, r.y0, kInk, 1);
    add_text(d, format_fixed(t, step_decimals(ts)), x, r.y0 - tick - 0.2 * fp, 0.85 * fp, HAlign::Center,
             VAlign::Top);
  }
  add_text(d, "time (s)", 0.5 * (r.x0 + r.x1), r.y0 - 2.0 * fp, 0.9 * fp, HAlign::Center, VAlign::Top);
  // Height axis.
  const double hs = nice_step(v.h1_m - v.h0_m, std::max(2.0, r.h() / (3.0 * fp)));
  for (double h : ticks(v.h0_m, v.h1_m, hs)) {
    const double y = v.y_of(h);
    add_line(d, r.x0 - tick, y, r.x0, y, kInk, 1);
    add_text(d, format_fixed(h, step_decimals(hs)), r.x0 - tick - 0.2 * fp, y, 0.85 * fp, HAlign::Right,
             VAlign::Center);
  }
  add_text(d, "height (m)", r.x0 - 4.0 * fp, 0.5 * (r.y0 + r.y1), 0.9 * fp, HAlign::Center, VAlign::Center, 90);
}

// The running measurements: the flow waves (the paper's c and f) and the static front, with errors.
std::string speed_line(const FrameLabels& l, const std::vector<FrontMark>& fronts) {
  int live = 0;
  for (const FrontMark& f : fronts) live += f.live ? 1 : 0;
  return "flow waves " + format_value_error(l.speed_m_per_s, l.speed_err_m_per_s, "m/s") + ", " +
         format_value_error(l.frequency_hz, l.frequency_err_hz, "Hz") + "   opening front " +
         format_value_error(l.static_speed_m_per_s, l.static_speed_err_m_per_s, "m/s") + "   fronts " +
         std::to_string(live) + " live / " + std::to_string(fronts.size()) +
         (l.fronts_not_drawn > 0 ? " +" + std::to_string(l.fronts_not_drawn) + " off c" : "");
}

std::string scene_line(const FrameLabels& l) {
  return "G = " + format_fixed(l.gravity_g, 2) + " g     E = " + format_pretty(l.youngs_modulus_pa, 2) +
         " Pa     D = " + format_fixed(l.outlet_width_m, 1) + " m     Γ = " + format_pretty(l.gamma, 3);
}

}  // namespace

bool front_segment(const FrontMark& f, double time_s, const SpacetimeView& v, double* t0, double* h0,
                   double* t1, double* h1) {
  const double t_end = front_end_time(f, time_s);
  *t0 = f.birth_time_s;
  *h0 = f.birth_height_m;
  *t1 = t_end;
  *h1 = f.height_at(t_end);
  if (!(t_end >= f.birth_time_s) || !std::isfinite(*h1)) return false;
  return clip_segment(t0, h0, t1, h1, v.t0_s, v.t1_s, v.h0_m, v.h1_m);
}

Layout build_frame(const FrameInput& in, int width_px, int height_px, DrawList* out, FramePhases* phases) {
  using Clock = std::chrono::steady_clock;
  auto t = Clock::now();
  // Adds the time since the last lap to *slot (when phases are wanted).
  auto lap = [&](double FramePhases::*slot) {
    if (!phases) return;
    const auto now = Clock::now();
    phases->*slot += std::chrono::duration<double, std::milli>(now - t).count();
    t = now;
  };
  if (phases) phases->discs_ms = phases->panel_ms = phases->marks_ms = 0;
  const ColorMap& cmap = ColorMap::cool_warm();
  Layout L = compute_layout(in, width_px, height_px);
  const double fp = L.font_px;
  out->canvas.reset(width_px, height_px, kPageColor);
  out->clear_overlays();
  draw_silo(in, L.silo, cmap, &out->canvas);
  lap(&FramePhases::discs_ms);
  annotate_silo(in, L, out);
  lap(&FramePhases::marks_ms);
  annotate_bar(L.silo_bar, in.vy_min_m_per_s, in.vy_max_m_per_s, "particle v_y (m/s)", fp, cmap, out);
  lap(&FramePhases::panel_ms);
  if (!L.spacetime.px.empty()) {
    draw_field(in.spacetime, L.spacetime, cmap, &out->canvas);
    lap(&FramePhases::panel_ms);
    annotate_spacetime(in.spacetime, in.fronts, in.time_s, L, false, out);
    lap(&FramePhases::marks_ms);
    annotate_bar(L.spacetime_bar, L.spacetime.vmin_m_per_s, L.spacetime.vmax_m_per_s, in.spacetime.quantity + " (m/s)", fp, cmap,
                 out);
    lap(&FramePhases::panel_ms);
  }
  // Header: time and scene on the first line, wave measurements on the second.
  const double x = 0.6 * fp;
  std::string first = "t = " + format_fixed(in.time_s, 3) + " s     " + scene_line(in.labels);
  if (!in.labels.title.empty()) first = in.labels.title + "     " + first;
  add_text(out, first, x, height_px - 0.5 * fp, fp, HAlign::Left, VAlign::Top, 0, kInk, true);
  add_text(out, speed_line(in.labels, in.fronts), x, height_px - 2.0 * fp, fp, HAlign::Left, VAlign::Top);
  lap(&FramePhases::marks_ms);
  return L;
}

Layout build_spacetime_image(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                             const FrameLabels& labels, int width_px, int height_px, DrawList* out) {
  const ColorMap& cmap = ColorMap::cool_warm();
  Layout L = compute_spacetime_layout(field, kNaN, width_px, height_px);
  out->canvas.reset(width_px, height_px, kPageColor);
  out->clear_overlays();
  draw_field(field, L.spacetime, cmap, &out->canvas);
  annotate_spacetime(field, fronts, kNaN, L, true, out);
  annotate_bar(L.spacetime_bar, L.spacetime.vmin_m_per_s, L.spacetime.vmax_m_per_s, field.quantity + " (m/s)", L.font_px,
               cmap, out);
  std::string title = "spacetime: " + field.quantity + "     " + speed_line(labels, fronts);
  if (!labels.title.empty()) title = labels.title + "     " + title;
  add_text(out, title, L.spacetime.px.x0, height_px - 0.5 * L.font_px, L.font_px, HAlign::Left, VAlign::Top, 0,
           kInk, true);
  return L;
}

}  // namespace silo::render
