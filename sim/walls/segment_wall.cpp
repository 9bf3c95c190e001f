#include "sim/walls/segment_wall.h"

#include <algorithm>
#include <cmath>

namespace silo::sim {

SegmentWall::SegmentWall(std::string id, double ax, double ay, double bx, double by, double nx, double ny)
    : id_(std::move(id)), ax_(ax), ay_(ay), bx_(bx), by_(by), nx_(nx), ny_(ny), ex_(bx - ax), ey_(by - ay),
      inv_len2_(1.0 / ((bx - ax) * (bx - ax) + (by - ay) * (by - ay))) {}

std::pair<double, double> SegmentWall::blocked_at(double y) const {
  const double y0 = std::min(ay_, by_), y1 = std::max(ay_, by_);
  if (y < y0 || y > y1 || ey_ == 0.0) return {0.0, 0.0};
  const double xl = ax_ + (y - ay_) / ey_ * ex_;  // the line's x at height y
  // The outer side is where n points away from: to the left of the line if n_x > 0.
  return nx_ > 0.0 ? std::pair{-1e300, xl} : std::pair{xl, 1e300};
}

}  // namespace silo::sim
