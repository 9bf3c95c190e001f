#include "sim/walls/plane_wall.h"

namespace silo::sim {

// The wall's line from y_bottom to y_top, for vertical walls; otherwise the segment of the line
// through a between those heights.
std::vector<Polyline> PlaneWall::outline(bool) const {
  if (ny_ == 0.0) return {{{ax_, y_bottom_}, {ax_, y_top_}}};
  // x on the line at height y: (x − a_x) n_x + (y − a_y) n_y = 0
  auto x_at = [&](double y) { return nx_ != 0.0 ? ax_ - (y - ay_) * ny_ / nx_ : ax_; };
  return {{{x_at(y_bottom_), y_bottom_}, {x_at(y_top_), y_top_}}};
}

}  // namespace silo::sim
