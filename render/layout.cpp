#include "render/layout.h"

#include <algorithm>
#include <cmath>

namespace silo::render {
namespace {

// Widths of the pieces around the panels, in units of the base font size.
constexpr double kHeaderFont = 4.3;      // two lines of labels at the top
constexpr double kFooterFont = 3.4;      // time tick labels + axis title
constexpr double kTickLabelFont = 3.4;   // room for height tick labels left of a strip / panel
constexpr double kBarGapFont = 0.9;      // gap between a panel and its colour bar
constexpr double kBarWidthFont = 1.0;    // colour bar width
constexpr double kBarLabelFont = 3.0;    // tick labels right of a bar
constexpr double kBarTitleFont = 1.6;    // rotated bar title
constexpr double kMarginFont = 0.6;      // outer margins

int px(double font, double units) { return static_cast<int>(std::lround(font * units)); }

// Time axis of a spacetime field: explicit ends, else first sample to max(now, last sample).
void time_axis(const SpacetimeField& f, double time_s, double* t0, double* t1) {
  *t0 = !std::isnan(f.t_axis_min_s) ? f.t_axis_min_s : (f.times_s.empty() ? 0.0 : f.times_s.front());
  // time_s may be NaN (the whole-run image has no "now"): then the last sample ends the axis.
  double last = f.times_s.empty() ? time_s : (std::isnan(time_s) ? f.times_s.back() : std::max(time_s, f.times_s.back()));
  *t1 = !std::isnan(f.t_axis_max_s) ? f.t_axis_max_s : last;
  if (!(*t1 > *t0)) *t1 = *t0 + 1.0;
}

// Height axis: the bin edges of the field, else [0, fallback].
void height_axis(const SpacetimeField& f, double fallback_m, double* h0, double* h1) {
  const auto& h = f.heights_m;
  if (h.size() >= 2) {
    const double dh = (h.back() - h.front()) / (h.size() - 1);
    *h0 = h.front() - 0.5 * dh;
    *h1 = h.back() + 0.5 * dh;
    if (f.h_axis_max_m > *h0 && f.h_axis_max_m < *h1) *h1 = f.h_axis_max_m;  // the column, not the whole silo
  } else if (h.size() == 1) {
    *h0 = 0.0;
    *h1 = std::max(2.0 * h[0], 1.0);
  } else {
    *h0 = 0.0;
    *h1 = fallback_m > 0 ? fallback_m : 1.0;
  }
}

// Fills view.px from a field rectangle and the axes ranges.
void place_spacetime(const SpacetimeField& f, double time_s, double fallback_h, const PixelRect& r,
                     SpacetimeView* v) {
  v->px = r;
  time_axis(f, time_s, &v->t0_s, &v->t1_s);
  height_axis(f, fallback_h, &v->h0_m, &v->h1_m);
  spacetime_range(f, &v->vmin_m_per_s, &v->vmax_m_per_s);
}

}  // namespace

bool SiloView::to_pixel(double x_m, double y_m, double* px_out, double* py_out) const {
  const int s = strip_of(y_m);
  if (s < 0) return false;
  const SiloStrip& st = strips[s];
  *px_out = st.px.x0 + (x_m - window.x0_m) * px_per_m;
  *py_out = st.px.y0 + (y_m - st.y0_m) * px_per_m;
  return true;
}

int SiloView::strip_of(double y_m) const {
  for (std::size_t i = 0; i < strips.size(); ++i)
    if (y_m >= strips[i].y0_m && y_m < strips[i].y1_m) return static_cast<int>(i);
  return -1;
}

WindowM default_silo_window(const FrameInput& in) {
  double top = in.fill_height_m;
  if (std::isnan(top)) {
    top = 0.0;
    for (std::size_t i = 0; i < in.y_m.size(); ++i)
      top = std::max(top, in.y_m[i] + (i < in.radius_m.size() ? in.radius_m[i] : 0.0));
  }
  // An empty silo still shows the outlet region: at least one silo width tall.
  top = std::clamp(top, std::min(in.width_m, in.height_m), in.height_m);
  const double margin = 0.02 * top;
  return {0.0, -margin, in.width_m, top + margin};
}

void spacetime_range(const SpacetimeField& f, double* vmin, double* vmax) {
  if (!std::isnan(f.vmin_m_per_s) && !std::isnan(f.vmax_m_per_s) && f.vmax_m_per_s > f.vmin_m_per_s) {
    *vmin = f.vmin_m_per_s;
    *vmax = f.vmax_m_per_s;
    return;
  }
  double m = 0.0;
  for (double v : f.vy_m_per_s)
    if (std::isfinite(v)) m = std::max(m, std::abs(v));
  if (!(m > 0)) m = 1.0;
  *vmin = -m;
  *vmax = m;
}

Layout compute_layout(const FrameInput& in, int width_px, int height_px) {
  Layout L;
  L.width_px = width_px;
  L.height_px = height_px;
  const double fp = std::clamp(height_px * 0.019, 9.0, 40.0);
  L.font_px = fp;
  const int top = height_px - px(fp, kHeaderFont);
  const int bottom = px(fp, kFooterFont);
  const int panel_h = std::max(1, top - bottom);
  const int margin = px(fp, kMarginFont);
  const int label_w = px(fp, kTickLabelFont);
  const int bar_total = px(fp, kBarGapFont) + px(fp, kBarWidthFont) + px(fp, kBarLabelFont) + px(fp, kBarTitleFont);

  // --- silo strips: choose k to maximise the scale s = min(s_height(k), s_width(k)).
  const WindowM w = in.zoom ? *in.zoom : default_silo_window(in);
  const double wv = std::max(w.width_m(), 1e-9), hv = std::max(w.height_m(), 1e-9);
  const int silo_budget = static_cast<int>(0.5 * width_px);  // the silo takes at most half the width
  int best_k = 1;
  double best_s = 0;
  for (int k = 1; k <= 8; ++k) {
    //   s_height = panel_h / (hv / k),  s_width = (budget - k * label_w - bar_total) / (k * wv)
    const double s_h = panel_h / (hv / k);
    const double s_w = (silo_budget - margin - k * label_w - bar_total) / (k * wv);
    const double s = std::min(s_h, s_w);
    if (s > best_s * 1.0001) {
      best_s = s;
      best_k = k;
    }
  }
  best_s = std::max(best_s, 1e-6);
  SiloView& sv = L.silo;
  sv.window = w;
  const int strip_w = std::max(1, static_cast<int>(std::floor(wv * best_s)));
  sv.px_per_m = strip_w / wv;
  const int strip_h = std::min(panel_h, static_cast<int>(std::ceil(hv / best_k * sv.px_per_m)));
  const double strip_span_m = strip_h / sv.px_per_m;
  int x = margin + label_w;
  for (int i = 0; i < best_k; ++i) {
    SiloStrip st;
    st.px = {x, top - strip_h, x + strip_w, top};
    st.y0_m = w.y0_m + i * strip_span_m;
    st.y1_m = st.y0_m + strip_span_m;
    sv.strips.push_back(st);
    x += strip_w + label_w;
  }
  x -= label_w;  // right edge of the last strip
  const int bar_h = std::min(strip_h, static_cast<int>(0.75 * panel_h));
  L.silo_bar = {x + px(fp, kBarGapFont), top - bar_h, x + px(fp, kBarGapFont) + px(fp, kBarWidthFont), top};
  const int silo_end = x + bar_total;

  // --- spacetime panel to the right.
  const int st_x0 = silo_end + px(fp, kTickLabelFont + 1.6);
  const int st_x1 = width_px - margin - bar_total;
  if (st_x1 - st_x0 >= px(fp, 4.0)) {
    const double fallback_h = w.y1_m;
    place_spacetime(in.spacetime, in.time_s, fallback_h, {st_x0, bottom, st_x1, top}, &L.spacetime);
    L.spacetime_bar = {st_x1 + px(fp, kBarGapFont), top - static_cast<int>(0.75 * panel_h),
                       st_x1 + px(fp, kBarGapFont) + px(fp, kBarWidthFont), top};
  }
  return L;
}

Layout compute_spacetime_layout(const SpacetimeField& f, double time_s, int width_px, int height_px) {
  Layout L;
  L.width_px = width_px;
  L.height_px = height_px;
  const double fp = std::clamp(height_px * 0.019, 9.0, 40.0);
  L.font_px = fp;
  const int top = height_px - px(fp, 2.2);
  const int bottom = px(fp, kFooterFont);
  const int bar_total = px(fp, kBarGapFont) + px(fp, kBarWidthFont) + px(fp, kBarLabelFont) + px(fp, kBarTitleFont);
  const int x0 = px(fp, kMarginFont + kTickLabelFont + 1.6);
  const int x1 = width_px - px(fp, kMarginFont) - bar_total;
  place_spacetime(f, time_s, 1.0, {x0, bottom, std::max(x0 + 1, x1), top}, &L.spacetime);
  L.spacetime_bar = {x1 + px(fp, kBarGapFont), top - static_cast<int>(0.75 * (top - bottom)),
                     x1 + px(fp, kBarGapFont) + px(fp, kBarWidthFont), top};
  return L;
}

}  // namespace silo::render
