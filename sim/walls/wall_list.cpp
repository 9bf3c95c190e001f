#include "sim/walls/wall_list.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/walls/floor_wall.h"
#include "sim/walls/plane_wall.h"
#include "sim/walls/segment_wall.h"

namespace silo::sim {

std::vector<std::string> flat_silo_wall_ids() { return {"left", "right", "front", "back", "floor"}; }

// The flat silo: side walls x = 0 (n = +x) and x = W (n = −x), the floor y = 0 with the outlet
// [W/2 − D/2, W/2 + D/2]. With silo.hopper_half_angle_deg = θ > 0, two inclined walls run from the
// outlet's edges up to the side walls at a half-angle θ from the vertical, meeting them at
// h = (W − D)/2 / tan θ; the side walls start there, and the floor is the outlet's plug alone.
WallList::WallList(const SimConfig& cfg) : width_m_(cfg.width_m) {
  const double W = cfg.width_m, H = cfg.height_m;
  const double x_left = 0.5 * (cfg.width_m - cfg.outlet_width_m), x_right = 0.5 * (cfg.width_m + cfg.outlet_width_m);
  const double theta = cfg.hopper_half_angle_deg * M_PI / 180.0;
  hopper_height_m_ = theta > 0 ? x_left / std::tan(theta) : 0.0;
  const double side_bottom = hopper_height_m_;
  slot_ids_ = flat_silo_wall_ids();
  auto add = [&](std::shared_ptr<const Wall> w, int slot) {
    if (slot >= static_cast<int>(slot_ids_.size())) slot_ids_.push_back(w->id());
    slot_.push_back(slot);
    edge_bits_ |= static_cast<std::uint8_t>(1u << slot);
    bounds_.push_back(w->bounds());
    kind_.push_back(dynamic_cast<const PlaneWall*>(w.get())     ? Kind::Plane
                    : dynamic_cast<const FloorWall*>(w.get())   ? Kind::Floor
                    : dynamic_cast<const SegmentWall*>(w.get()) ? Kind::Segment
                                                                 : Kind::Other);
    walls_.push_back(std::move(w));
  };
  add(std::make_shared<PlaneWall>("left", 0.0, 0.0, 1.0, 0.0, side_bottom, H), kSlotLeft);
  add(std::make_shared<PlaneWall>("right", W, 0.0, -1.0, 0.0, side_bottom, H), kSlotRight);
  if (!has_hopper()) {
    add(std::make_shared<FloorWall>("floor", x_left, x_right, W, false), kSlotFloor);
    return;
  }
  add(std::make_shared<FloorWall>("floor", x_left, x_right, W, true), kSlotFloor);
  // Inward normals: the left wall from (x_left, 0) up to (0, h) has n ∝ (h, x_left), the right one
  // from (x_right, 0) up to (W, h) has n ∝ (−h, W − x_right).
  const double h = hopper_height_m_, len = std::hypot(h, x_left);
  add(std::make_shared<SegmentWall>("hopper_left", x_left, 0.0, 0.0, h, h / len, x_left / len), kSlotFloor + 1);
  add(std::make_shared<SegmentWall>("hopper_right", x_right, 0.0, W, h, -h / len, (W - x_right) / len), kSlotFloor + 2);
}

bool WallList::within(double x, double y, double reach, bool plug_closed) const {
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (near_bounds(k, x, y, reach) && nearest(k, x, y, plug_closed).distance < reach) return true;
  return false;
}

const Wall* WallList::behind(double x, double y, bool plug_closed, double depth) const {
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (near_bounds(k, x, y, depth) && nearest(k, x, y, plug_closed).distance < -depth) return walls_[k].get();
  return nullptr;
}

double WallList::open_width_m(double y) const {
  double lo = 0.0, hi = width_m_;  // the open interval at height y: the walls take from either side
  for (const auto& w : walls_) {
    const auto [b0, b1] = w->blocked_at(y);
    if (!(b0 < b1)) continue;
    if (b0 <= lo) lo = std::max(lo, b1);
    if (b1 >= hi) hi = std::min(hi, b0);
  }
  return std::max(0.0, hi - lo);
}

std::vector<Polyline> WallList::outline(bool plug_closed) const {
  std::vector<Polyline> out;
  for (const auto& w : walls_)
    for (Polyline& p : w->outline(plug_closed)) out.push_back(std::move(p));
  return out;
}

}  // namespace silo::sim
