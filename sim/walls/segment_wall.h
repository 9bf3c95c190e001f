// A flat wall of finite extent: the segment from a to b in the x–y plane, with its inward side given
// by the normal n of the line (the hopper's inclined walls). Its ends are real corners: beyond them the
// nearest point is the end itself and the normal points from it to the centre, as at the outlet's edges.
// The distance is signed by the side of the line over the segment's length: a centre on the outer side
// there is outside the silo; beyond the ends it is near a corner (the outlet's edge), not behind.
#pragma once
#include <algorithm>
#include <cmath>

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
  WallPoint nearest(double x, double y, bool) const override { return nearest_point(x, y); }
  WallPoint nearest_point(double x, double y) const;  // the same, not virtual (inlined in the force loop)
  std::vector<Polyline> outline(bool) const override { return {{{ax_, ay_}, {bx_, by_}}}; }
  std::array<double, 4> bounds() const override {
    return {std::min(ax_, bx_), std::max(ax_, bx_), std::min(ay_, by_), std::max(ay_, by_)};
  }
  // The x-interval the segment's outer side takes at height y, between the line and the box side it
  // closes against (the side where n points away from).
  std::pair<double, double> blocked_at(double y) const override;

 private:
  std::string id_;
  double ax_, ay_, bx_, by_, nx_, ny_;
  double ex_, ey_, inv_len2_;  // b − a and 1/|b − a|²
};

inline WallPoint SegmentWall::nearest_point(double x, double y) const {
  const double px = x - ax_, py = y - ay_;
  const double t_line = (px * ex_ + py * ey_) * inv_len2_;
  const double t = std::clamp(t_line, 0.0, 1.0);
  const double dx = px - t * ex_, dy = py - t * ey_;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (!(d > 0.0)) return {0.0, nx_, ny_};
  // Behind the wall only over its length: beyond an end the centre is near a corner, on open ground
  // (a sphere falling past the outlet's edge lies beyond the line's extension, not behind the wall).
  const bool behind = t_line > 0.0 && t_line < 1.0 && px * nx_ + py * ny_ < 0.0;
  const double s = behind ? -1.0 : 1.0;
  // Behind the surface the contact normal still points into the silo: the sphere is pushed back in.
  return {s * d, s * dx / d, s * dy / d};
}

}  // namespace silo::sim
