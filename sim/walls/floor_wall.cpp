#include "sim/walls/floor_wall.h"


namespace silo::sim {

std::vector<Polyline> FloorWall::outline(bool) const {
  if (plug_only_) return {};
  return {{{0.0, 0.0}, {x_left_, 0.0}}, {{x_right_, 0.0}, {width_, 0.0}}};
}

}  // namespace silo::sim
