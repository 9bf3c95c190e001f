#include "sim/walls/floor_wall.h"

#include <limits>

namespace silo::sim {

namespace {
// The nearest point is the corner (ex, 0): distance |p − e|, normal (p − e)/|p − e|.
WallPoint corner(double ex, double x, double y) {
  const double dx = x - ex;
  const double d2 = dx * dx + y * y;
  if (d2 <= 0.0) return {0.0, 0.0, 1.0};
  const double d = __builtin_sqrt(d2);
  return {d, dx / d, y / d};
}
}  // namespace

WallPoint FloorWall::nearest(double x, double y, bool plug_closed) const {
  if (plug_only_) {
    // Out of the plug: the outlet is open down to the inclines' ends; below y = 0 on either side of it
    // is the silo's floor slab (a centre there is outside, as under a flat silo's floor).
    if (!plug_closed) {
      if (y < 0.0 && (x < x_left_ || x > x_right_)) return {y, 0.0, 1.0};
      return {std::numeric_limits<double>::infinity(), 0.0, 1.0};
    }
    if (x < x_left_ || x > x_right_) return corner(x < x_left_ ? x_left_ : x_right_, x, y);
    return {y, 0.0, 1.0};
  }
  if (plug_closed || x <= x_left_ || x >= x_right_) return {y, 0.0, 1.0};
  return corner((x - x_left_ < x_right_ - x) ? x_left_ : x_right_, x, y);
}

std::vector<Polyline> FloorWall::outline(bool) const {
  if (plug_only_) return {};
  return {{{0.0, 0.0}, {x_left_, 0.0}}, {{x_right_, 0.0}, {width_, 0.0}}};
}

}  // namespace silo::sim
