// The silo's walls: side walls x = 0 and x = W, front/back walls z = 0 and z = depth
// (quasi-2D only), and a flat bottom y = 0 with an outlet of width D centred at W/2 whose
// edges are real corners (lines along z at (x_left, 0) and (x_right, 0)). While the plug is
// in, the bottom is one plane across the outlet.
#pragma once

namespace silo::sim {

struct SiloGeometry {
  double width = 0, height = 0, depth = 0;   // m
  double outlet_left = 0, outlet_right = 0;  // x of the outlet edges, m
  bool plug_closed = true;
  bool has_depth_walls = true;               // false in the strict 2D model
  double exit_y = -1.0;                      // particles whose centre falls below this have left, m
};

// Closest point of the bottom (with the outlet open) to a centre (x, y): returns the distance
// and the unit normal from the bottom towards the centre. On the floor segments the closest
// point is straight below; over the outlet it is the nearer edge.
struct BottomContact {
  double distance, nx, ny;
};

inline BottomContact closest_bottom(const SiloGeometry& g, double x, double y) {
  if (g.plug_closed || x <= g.outlet_left || x >= g.outlet_right) return {y, 0.0, 1.0};
  const double ex = (x - g.outlet_left < g.outlet_right - x) ? g.outlet_left : g.outlet_right;
  const double dx = x - ex;
  const double d2 = dx * dx + y * y;
  if (d2 <= 0.0) return {0.0, 0.0, 1.0};
  const double d = __builtin_sqrt(d2);
  return {d, dx / d, y / d};
}

}  // namespace silo::sim
