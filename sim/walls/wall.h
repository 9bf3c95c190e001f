// A wall of the silo (issue 12): a surface in the silo's x–y plane, extruded along z through the
// slab, that a sphere touches with the same Hertz–Mindlin contact as another sphere of infinite
// radius and mass (sim/wall_forces.cpp). Like LAMMPS's region->surface() for fix wall/gran/region,
// each wall answers one question for a sphere centre (x, y): how far is its surface, and along which
// normal. Everything that depends on the walls asks them: the forces, the overlap and "outside the
// silo" checks, the virial, the outline that render draws, the open width that analysis divides by,
// and the particle creation.
//
// The front and back walls (z = 0 and z = depth) are not in this list: nearly every sphere touches
// one of them at every step, so they keep their own vectorised loop (wall_forces.cpp) and their
// fixed slots (WallList, sim/walls/wall_list.h).
//
// A new wall type is a class here (one header and its .cpp in sim/walls/) and the scene keys that
// place it (sim/walls/wall_list.cpp builds the list from the scene; app/scene_keys.cpp names keys).
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace silo::sim {

// The nearest point of a wall's surface to a centre: the signed distance (negative when the centre
// is behind the surface, i.e. outside the silo), and the unit normal from the surface towards the
// centre (the contact normal).
struct WallPoint {
  double distance, nx, ny;
};

using Polyline = std::vector<std::pair<double, double>>;  // (x, y) vertices, m

class Wall {
 public:
  virtual ~Wall() = default;
  // The wall's name in checkpoints and messages ("left", "floor", "hopper_left", ...).
  virtual const std::string& id() const = 0;
  // The nearest surface point to centre (x, y); the plug is in while `plug_closed`.
  virtual WallPoint nearest(double x, double y, bool plug_closed) const = 0;
  // The wall as drawn, in the x–y plane (render's outline).
  virtual std::vector<Polyline> outline(bool plug_closed) const = 0;
  // A box holding the wall's surface (x0, x1, y0, y1; infinite for a plane): a centre farther than
  // `reach` from it is farther than `reach` from the wall (the cheap test before nearest()).
  virtual std::array<double, 4> bounds() const = 0;
  // The x-interval [x0, x1] of height y that the wall takes from the box [0, W] (nothing: x0 ≥ x1),
  // for the open width that analysis divides φ by and for the particle creation.
  virtual std::pair<double, double> blocked_at(double y) const { return {0.0, 0.0}; }
};

}  // namespace silo::sim
