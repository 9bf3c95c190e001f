// The silo's walls as data (issue 12): one list, built from the scene, that drives the forces, the
// overlap and "outside" checks, the virial, the outline render draws, the open width analysis divides
// φ by, and where particles may be created.
//
// History slots. Every wall has a slot in each particle's wall history (Particles::wall_h) and in the
// checkpoint's [particle][slot][xyz] layout, named by the wall's id (Checkpoint::wall_ids). The flat
// silo's five come first in the order they always had (left, right, front, back, floor), so its state
// hashes and its checkpoints are those from before the list; a hopper's inclined walls follow.
// The front and back walls have slots but no Wall object: they keep their vectorised loop.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/walls/floor_wall.h"
#include "sim/walls/plane_wall.h"
#include "sim/walls/segment_wall.h"
#include "sim/walls/wall.h"

namespace silo::sim {

inline constexpr int kSlotLeft = 0, kSlotRight = 1, kSlotFront = 2, kSlotBack = 3, kSlotFloor = 4;
inline constexpr int kMaxWallSlots = 8;  // a byte of touch bits per particle (Particles::wall_touch)

// The slot ids of the flat silo, the layout of checkpoints written before the ids were stored.
std::vector<std::string> flat_silo_wall_ids();

class WallList {
 public:
  explicit WallList(const SimConfig& cfg);

  int slots() const { return static_cast<int>(slot_ids_.size()); }
  const std::vector<std::string>& slot_ids() const { return slot_ids_; }
  // The walls other than front and back, in the order their forces add, and each one's slot.
  std::size_t size() const { return walls_.size(); }
  const Wall& wall(std::size_t k) const { return *walls_[k]; }
  int slot(std::size_t k) const { return slot_[k]; }
  // Touch bits of those walls' slots (Particles::wall_touch).
  std::uint8_t edge_bits() const { return edge_bits_; }

  // Wall k's nearest point to centre (x, y): the built-in kinds without a virtual call (the force loop
  // and the checks call this for every candidate), any other kind through Wall::nearest.
  WallPoint nearest(std::size_t k, double x, double y, bool plug_closed) const;

  // Whether centre (x, y) lies within `reach` of wall k's bounds (the cheap test: farther, it is farther
  // than `reach` from the wall's surface, and not behind it).
  bool near_bounds(std::size_t k, double x, double y, double reach) const {
    const std::array<double, 4>& b = bounds_[k];
    return !(x < b[0] - reach || x > b[1] + reach || y < b[2] - reach || y > b[3] + reach);
  }

  // Whether centre (x, y) lies within `reach` of any of those walls' surfaces.
  bool within(double x, double y, double reach, bool plug_closed) const;
  // The wall a centre is more than `depth` behind (signed distance < −depth), or nullptr: outside the silo through it.
  const Wall* behind(double x, double y, bool plug_closed, double depth = 0.0) const;
  // The box width minus what the walls take at height y, m (analysis's bin volume).
  double open_width_m(double y) const;
  // Every wall's outline, in slot order.
  std::vector<Polyline> outline(bool plug_closed) const;
  bool has_hopper() const { return hopper_height_m_ > 0; }
  double hopper_height_m() const { return hopper_height_m_; }  // the wedge's top (its joints with the side walls)

 private:
  double width_m_ = 0;
  double hopper_height_m_ = 0;
  std::vector<std::shared_ptr<const Wall>> walls_;
  std::vector<std::array<double, 4>> bounds_;  // each wall's bounds(), for within()'s cheap test
  enum class Kind : std::uint8_t { Plane, Floor, Segment, Other };
  std::vector<Kind> kind_;  // immutable: copies share them
  std::vector<int> slot_;
  std::vector<std::string> slot_ids_;
  std::uint8_t edge_bits_ = 0;
};

inline WallPoint WallList::nearest(std::size_t k, double x, double y, bool plug_closed) const {
  const Wall* w = walls_[k].get();
  switch (kind_[k]) {
    case Kind::Plane: return static_cast<const PlaneWall*>(w)->nearest_point(x, y);
    case Kind::Floor: return static_cast<const FloorWall*>(w)->nearest_point(x, y, plug_closed);
    case Kind::Segment: return static_cast<const SegmentWall*>(w)->nearest_point(x, y);
    default: return w->nearest(x, y, plug_closed);
  }
}

}  // namespace silo::sim
