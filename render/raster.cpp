#include "render/raster.h"

#include <algorithm>
#include <cmath>

namespace silo::render {

void Canvas::reset(int w, int h, Rgb8 c) {
  width = w;
  height = h;
  rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = c.r;
    rgb[i + 1] = c.g;
    rgb[i + 2] = c.b;
  }
}

void Canvas::fill(const PixelRect& r, Rgb8 c) {
  const int x0 = std::max(0, r.x0), x1 = std::min(width, r.x1);
  const int y0 = std::max(0, r.y0), y1 = std::min(height, r.y1);
  for (int j = y0; j < y1; ++j)
    for (int i = x0; i < x1; ++i) set(i, j, c);
}

namespace {

// r intersected with the canvas.
PixelRect clip_to(const PixelRect& r, const Canvas& c) {
  return {std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, c.width), std::min(r.y1, c.height)};
}

}  // namespace

void draw_silo(const FrameInput& in, const SiloView& view, const ColorMap& cmap, Canvas* canvas) {
  const double s = view.px_per_m;
  for (const SiloStrip& st : view.strips) {
    const PixelRect clip = clip_to(st.px, *canvas);
    if (clip.empty()) continue;
    // Background: interior where 0 <= x <= width and 0 <= y <= height, outside elsewhere.
    for (int j = clip.y0; j < clip.y1; ++j) {
      const double y = st.y0_m + (j + 0.5 - st.px.y0) / s;
      for (int i = clip.x0; i < clip.x1; ++i) {
        const double x = view.window.x0_m + (i + 0.5 - st.px.x0) / s;
        const bool inside = x >= 0 && x <= in.width_m && y >= 0 && y <= in.height_m;
        canvas->set(i, j, inside ? kSiloInteriorColor : kOutsideSiloColor);
      }
    }
    // Discs: pixel (i, j) is covered when (i + 0.5 - cx)^2 + (j + 0.5 - cy)^2 <= r_px^2, with
    //   cx = x0_px + (x - window.x0) * s,  cy = y0_px + (y - strip.y0) * s,  r_px = r * s.
    const std::size_t n = in.x_m.size();
    for (std::size_t p = 0; p < n; ++p) {
      const double r = p < in.radius_m.size() ? in.radius_m[p] : 0.5;
      const double y = in.y_m[p];
      if (y + r < st.y0_m || y - r >= st.y1_m) continue;
      const double cx = st.px.x0 + (in.x_m[p] - view.window.x0_m) * s;
      const double cy = st.px.y0 + (y - st.y0_m) * s;
      const double rp = r * s;
      const Rgb8 c = cmap.map(p < in.vy_m_per_s.size() ? in.vy_m_per_s[p] : kNaN, in.vy_min_m_per_s,
                              in.vy_max_m_per_s);
      const int i0 = std::max(clip.x0, static_cast<int>(std::floor(cx - rp)));
      const int i1 = std::min(clip.x1 - 1, static_cast<int>(std::floor(cx + rp)));
      const int j0 = std::max(clip.y0, static_cast<int>(std::floor(cy - rp)));
      const int j1 = std::min(clip.y1 - 1, static_cast<int>(std::floor(cy + rp)));
      const double r2 = rp * rp;
      for (int j = j0; j <= j1; ++j) {
        const double dy = j + 0.5 - cy;
        for (int i = i0; i <= i1; ++i) {
          const double dx = i + 0.5 - cx;
          if (dx * dx + dy * dy <= r2) canvas->set(i, j, c);
        }
      }
      // Sub-pixel discs still mark their centre pixel.
      const int ci = static_cast<int>(std::floor(cx)), cj = static_cast<int>(std::floor(cy));
      if (ci >= clip.x0 && ci < clip.x1 && cj >= clip.y0 && cj < clip.y1) canvas->set(ci, cj, c);
    }
  }
}

namespace {

// Index of the sample nearest to v in a sorted vector, or -1 if v is beyond half a spacing of the ends.
int nearest_index(const std::vector<double>& a, double v) {
  const int n = static_cast<int>(a.size());
  if (n == 0) return -1;
  const double lo_half = n > 1 ? 0.5 * (a[1] - a[0]) : 0.5;
  const double hi_half = n > 1 ? 0.5 * (a[n - 1] - a[n - 2]) : 0.5;
  if (v < a.front() - lo_half || v > a.back() + hi_half) return -1;
  const auto it = std::lower_bound(a.begin(), a.end(), v);
  int i = static_cast<int>(it - a.begin());
  if (i == n) return n - 1;
  if (i > 0 && v - a[i - 1] <= a[i] - v) --i;
  return i;
}

}  // namespace

void draw_field(const SpacetimeField& f, const SpacetimeView& view, const ColorMap& cmap, Canvas* canvas) {
  const PixelRect& r = view.px;
  const int nt = static_cast<int>(f.times_s.size()), nh = static_cast<int>(f.heights_m.size());
  const bool ok = nt > 0 && nh > 0 && f.vy_m_per_s.size() >= static_cast<std::size_t>(nt) * nh;
  // Sample row of each pixel column (t at the pixel centre) and bin of each pixel row.
  std::vector<int> row(r.w(), -1), bin(r.h(), -1);
  if (ok) {
    for (int i = 0; i < r.w(); ++i)
      row[i] = nearest_index(f.times_s, view.t0_s + (i + 0.5) / r.w() * (view.t1_s - view.t0_s));
    for (int j = 0; j < r.h(); ++j)
      bin[j] = nearest_index(f.heights_m, view.h0_m + (j + 0.5) / r.h() * (view.h1_m - view.h0_m));
  }
  const PixelRect clip = clip_to(r, *canvas);
  // Colour index = floor((v - vmin) * 256 / (vmax - vmin)), clamped (ColorMap::map's rule, inlined);
  // neighbouring pixel columns usually share a sample row, so the colour is reused along a run.
  const double span = view.vmax_m_per_s - view.vmin_m_per_s;
  const double scale = span > 0 ? ColorMap::kSize / span : 0.0;  // as in ColorMap::map
  const Rgb8 none = cmap.no_data();
  for (int j = clip.y0 - r.y0; j < clip.y1 - r.y0; ++j) {
    std::uint8_t* p = canvas->rgb.data() + (static_cast<std::size_t>(r.y0 + j) * canvas->width + clip.x0) * 3;
    int last_row = -2;
    Rgb8 c = none;
    for (int i = clip.x0 - r.x0; i < clip.x1 - r.x0; ++i, p += 3) {
      if (row[i] != last_row) {
        last_row = row[i];
        c = none;
        if (row[i] >= 0 && bin[j] >= 0) {
          const double v = f.vy_m_per_s[static_cast<std::size_t>(row[i]) * nh + bin[j]];
          if (!std::isnan(v)) {
            const double u = std::floor((v - view.vmin_m_per_s) * scale);
            c = cmap.entry(u <= 0 ? 0 : (u >= ColorMap::kSize - 1 ? ColorMap::kSize - 1 : static_cast<int>(u)));
          }
        }
      }
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
    }
  }
}

void draw_bar_gradient(const PixelRect& r, const ColorMap& cmap, Canvas* canvas) {
  const PixelRect clip = clip_to(r, *canvas);
  for (int j = clip.y0; j < clip.y1; ++j) {
    const int k = std::clamp(static_cast<int>((j - r.y0 + 0.5) / r.h() * ColorMap::kSize), 0, ColorMap::kSize - 1);
    for (int i = clip.x0; i < clip.x1; ++i) canvas->set(i, j, cmap.entry(k));
  }
}

}  // namespace silo::render
