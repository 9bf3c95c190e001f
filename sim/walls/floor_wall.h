// The floor y = 0 with the outlet [x_left, x_right]. In the flat silo the floor runs from wall to wall,
// open over the outlet, whose edges are real corners (lines along z at (x_left, 0) and (x_right, 0));
// while the plug is in, it is one plane across the outlet. One history slot for the floor, its corners
// and the plug: a sphere that rolls from the floor over a corner keeps its contact.
// Below the floor beside the outlet is outside the silo. A centre there nearer to the line below an
// outlet edge than to the floor's top has left through the outlet and drifted under the edge (grains
// squeezed out at the paper's G = 10 g, E = 1e4): it feels no floor and falls to the exit plane. One
// nearer to the top was pressed into the floor from above and is pushed back up.
// Above a hopper the floor is the plug alone (the wedge's walls end at the outlet's edges, and those
// ends are the corners): across [x_left, x_right] while it is in, nothing once it is out.
#pragma once
#include <limits>

#include "sim/walls/wall.h"

namespace silo::sim {

class FloorWall final : public Wall {
 public:
  FloorWall(std::string id, double x_left, double x_right, double width, bool plug_only)
      : id_(std::move(id)), x_left_(x_left), x_right_(x_right), width_(width), plug_only_(plug_only) {}
  const std::string& id() const override { return id_; }
  // On the floor (or the plug) the nearest point is straight below; over the open outlet it is the
  // nearer edge; beyond the ends of a plug alone, the nearer end.
  WallPoint nearest(double x, double y, bool plug_closed) const override { return nearest_point(x, y, plug_closed); }
  WallPoint nearest_point(double x, double y, bool plug_closed) const;  // the same, not virtual (inlined in the force loop)
  // The floor on both sides of the outlet (the plug is not drawn).
  std::vector<Polyline> outline(bool plug_closed) const override;
  // The line y = 0 and below it (the floor goes on under the side walls; the corners and the plug lie on it).
  std::array<double, 4> bounds() const override { return {-1e300, 1e300, -1e300, 0.0}; }
  // Below the floor beside the outlet (y < 0): nearer to the line below an edge than to the top.
  bool under_an_edge(double x, double y) const { return (x <= x_left_ ? x_left_ - x : x - x_right_) < -y; }

 private:
  std::string id_;
  double x_left_, x_right_, width_;
  bool plug_only_;
};

namespace floor_detail {
// The nearest point is the corner (ex, 0): distance |p − e|, normal (p − e)/|p − e|.
inline WallPoint corner(double ex, double x, double y) {
  const double dx = x - ex;
  const double d2 = dx * dx + y * y;
  if (d2 <= 0.0) return {0.0, 0.0, 1.0};
  const double d = __builtin_sqrt(d2);
  return {d, dx / d, y / d};
}
}  // namespace floor_detail

inline WallPoint FloorWall::nearest_point(double x, double y, bool plug_closed) const {
  using floor_detail::corner;
  if (plug_only_) {
    // Out of the plug: the outlet is open down to the inclines' ends; below y = 0 on either side of it
    // is the silo's floor slab (a centre there is outside, as under a flat silo's floor).
    if (!plug_closed) {
      if (y < 0.0 && (x < x_left_ || x > x_right_) && !under_an_edge(x, y)) return {y, 0.0, 1.0};
      return {std::numeric_limits<double>::infinity(), 0.0, 1.0};
    }
    if (x < x_left_ || x > x_right_) return corner(x < x_left_ ? x_left_ : x_right_, x, y);
    return {y, 0.0, 1.0};
  }
  if (plug_closed) return {y, 0.0, 1.0};
  if (x <= x_left_ || x >= x_right_)
    return y < 0.0 && under_an_edge(x, y) ? WallPoint{std::numeric_limits<double>::infinity(), 0.0, 1.0} : WallPoint{y, 0.0, 1.0};
  return corner((x - x_left_ < x_right_ - x) ? x_left_ : x_right_, x, y);
}

}  // namespace silo::sim
