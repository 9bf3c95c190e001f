// The floor y = 0 with the outlet [x_left, x_right]. In the flat silo the floor runs from wall to wall,
// open over the outlet, whose edges are real corners (lines along z at (x_left, 0) and (x_right, 0));
// while the plug is in, it is one plane across the outlet. One history slot for the floor, its corners
// and the plug: a sphere that rolls from the floor over a corner keeps its contact.
// Above a hopper the floor is the plug alone (the wedge's walls end at the outlet's edges, and those
// ends are the corners): across [x_left, x_right] while it is in, nothing once it is out.
#pragma once
#include "sim/walls/wall.h"

namespace silo::sim {

class FloorWall final : public Wall {
 public:
  FloorWall(std::string id, double x_left, double x_right, double width, bool plug_only)
      : id_(std::move(id)), x_left_(x_left), x_right_(x_right), width_(width), plug_only_(plug_only) {}
  const std::string& id() const override { return id_; }
  // On the floor (or the plug) the nearest point is straight below; over the open outlet it is the
  // nearer edge; beyond the ends of a plug alone, the nearer end.
  WallPoint nearest(double x, double y, bool plug_closed) const override;
  // The floor on both sides of the outlet (the plug is not drawn).
  std::vector<Polyline> outline(bool plug_closed) const override;

 private:
  std::string id_;
  double x_left_, x_right_, width_;
  bool plug_only_;
};

}  // namespace silo::sim
