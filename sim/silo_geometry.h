// The silo's box and the state of its outlet: width, height and depth, the outlet's edges, whether
// the plug is in, and whether the front/back walls exist (quasi-2D only). The walls' surfaces are
// in sim/walls/ (the wall list); this is what the checks and the exit record need besides them.
#pragma once

namespace silo::sim {

struct SiloGeometry {
  double width = 0, height = 0, depth = 0;   // m
  double outlet_left = 0, outlet_right = 0;  // x of the outlet edges, m
  bool plug_closed = true;
  bool has_depth_walls = true;               // false in the strict 2D model
  double exit_y = -1.0;                      // particles whose centre falls below this have left, m
};

}  // namespace silo::sim
