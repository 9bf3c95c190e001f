#include "sim/walls/segment_wall.h"

#include <algorithm>
#include <cmath>

namespace silo::sim {

SegmentWall::SegmentWall(std::string id, double ax, double ay, double bx, double by, double nx, double ny)
    : id_(std::move(id)), ax_(ax), ay_(ay), bx_(bx), by_(by), nx_(nx), ny_(ny), ex_(bx - ax), ey_(by - ay),
      inv_len2_(1.0 / ((bx - ax) * (bx - ax) + (by - ay) * (by - ay))) {}

WallPoint SegmentWall::nearest(double x, double y, bool) const {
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

std::pair<double, double> SegmentWall::blocked_at(double y) const {
  const double y0 = std::min(ay_, by_), y1 = std::max(ay_, by_);
  if (y < y0 || y > y1 || ey_ == 0.0) return {0.0, 0.0};
  const double xl = ax_ + (y - ay_) / ey_ * ex_;  // the line's x at height y
  // The outer side is where n points away from: to the left of the line if n_x > 0.
  return nx_ > 0.0 ? std::pair{-1e300, xl} : std::pair{xl, 1e300};
}

}  // namespace silo::sim
