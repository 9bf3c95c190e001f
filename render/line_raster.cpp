#include "render/line_raster.h"

#include <algorithm>
#include <cmath>

namespace silo::render {

void draw_line(const LineSeg& s, Canvas* canvas) {
  const int w = std::max(1, s.width_px);
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  // Work in (major u, minor v) coordinates; u runs over pixel centres u_c = k + 0.5 in [u_lo, u_hi).
  const double u0 = x_major ? s.x0 : s.y0, u1 = x_major ? s.x1 : s.y1;
  const double v0 = x_major ? s.y0 : s.x0, v1 = x_major ? s.y1 : s.x1;
  const double u_lo = std::min(u0, u1), u_hi = std::max(u0, u1);
  const double slope = u1 != u0 ? (v1 - v0) / (u1 - u0) : 0.0;
  const int n_major = x_major ? canvas->width : canvas->height;
  const int n_minor = x_major ? canvas->height : canvas->width;
  // Columns k with u_lo <= k + 0.5 < u_hi; a zero-length segment covers its own pixel column.
  int k0 = static_cast<int>(std::ceil(u_lo - 0.5));
  int k1 = static_cast<int>(std::ceil(u_hi - 0.5)) - 1;
  if (u_hi == u_lo) k1 = k0 = static_cast<int>(std::floor(u_lo));
  k0 = std::max(k0, 0);
  k1 = std::min(k1, n_major - 1);
  for (int k = k0; k <= k1; ++k) {
    // Height of the line at the column's centre; the w pixels whose centres are nearest to it, a tie
    // going to the lower ones: rows m .. m + w - 1 with m = ceil(v - w / 2 - 1/2) (so a 1 px line on the
    // boundary y = Y between two rows takes row Y - 1, as Mesa does).
    const double v = v0 + slope * (k + 0.5 - u0);
    const int m0 = static_cast<int>(std::ceil(v - 0.5 * w - 0.5));
    const int lo = std::max(m0, 0), hi = std::min(m0 + w, n_minor);
    for (int m = lo; m < hi; ++m) {
      if (x_major) canvas->set(k, m, s.color);
      else canvas->set(m, k, s.color);
    }
  }
}

void draw_lines(const std::vector<LineSeg>& segs, Canvas* canvas) {
  for (const LineSeg& s : segs) draw_line(s, canvas);
}

}  // namespace silo::render
