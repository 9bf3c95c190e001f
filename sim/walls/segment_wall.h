// A flat wall of finite extent: the segment from a to b in the x–y plane, with its inward side given
// by the normal n of the line (the hopper's inclined walls). Its ends are real corners: beyond them the
// nearest point is the end itself and the normal points from it to the centre, as at the outlet's edges.
// The distance is signed by the side of the line over the segment's length: a centre on the outer side
// there is outside the silo; beyond the ends it is near a corner (the outlet's edge), not behind.
#pragma once
#include "sim/walls/wall.h"

namespace silo::sim {

class SegmentWall final : public Wall {
 public:
  // n is the unit normal of the line a–b that points into the silo.
  SegmentWall(std::string id, double ax, double ay, double bx, double by, double nx, double ny);
  const std::string& id() const override { return id_; }
  //   t = clamp((p − a) · (b − a) / |b − a|², 0, 1),  c = a + t (b − a),  distance = ±|p − c|,
  // the normal (p − c)/|p − c| (n where the centre lies on the surface), the sign that of (p − a) · n
  // where 0 < t < 1 before clamping, positive beyond the ends.
  WallPoint nearest(double x, double y, bool) const override;
  std::vector<Polyline> outline(bool) const override { return {{{ax_, ay_}, {bx_, by_}}}; }
  // The x-interval the segment's outer side takes at height y, between the line and the box side it
  // closes against (the side where n points away from).
  std::pair<double, double> blocked_at(double y) const override;

 private:
  std::string id_;
  double ax_, ay_, bx_, by_, nx_, ny_;
  double ex_, ey_, inv_len2_;  // b − a and 1/|b − a|²
};

}  // namespace silo::sim
