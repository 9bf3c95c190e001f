// A flat wall: the half-plane (p − a) · n ≥ 0 of the silo, its surface the line through a with
// normal n (the side walls x = 0, n = +x, and x = W, n = −x).
#pragma once
#include "sim/walls/wall.h"

namespace silo::sim {

class PlaneWall final : public Wall {
 public:
  // The outline runs from y_bottom to y_top (a vertical wall above a hopper starts at its joint).
  PlaneWall(std::string id, double ax, double ay, double nx, double ny, double y_bottom, double y_top)
      : id_(std::move(id)), ax_(ax), ay_(ay), nx_(nx), ny_(ny), y_bottom_(y_bottom), y_top_(y_top) {}
  const std::string& id() const override { return id_; }
  // distance = (x − a_x) n_x + (y − a_y) n_y. With n = (±1, 0) this is exactly ±(x − a_x): the side
  // walls' arithmetic before the wall list (R − x and R − (W − x)), bit for bit.
  WallPoint nearest(double x, double y, bool) const override { return nearest_point(x, y); }
  WallPoint nearest_point(double x, double y) const { return {(x - ax_) * nx_ + (y - ay_) * ny_, nx_, ny_}; }
  std::vector<Polyline> outline(bool) const override;
  // A vertical wall is the line x = a_x and the half-plane behind it (a centre there is outside, and
  // its contact pushes it back); any other plane is unbounded.
  std::array<double, 4> bounds() const override {
    constexpr double inf = 1e300;
    if (ny_ != 0.0) return {-inf, inf, -inf, inf};
    return nx_ > 0.0 ? std::array<double, 4>{-inf, ax_, -inf, inf} : std::array<double, 4>{ax_, inf, -inf, inf};
  }

 private:
  std::string id_;
  double ax_, ay_, nx_, ny_;
  double y_bottom_, y_top_;  // the outline's extent in y
};

}  // namespace silo::sim
