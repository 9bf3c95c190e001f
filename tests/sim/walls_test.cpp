// The wall list (sim/walls/, issue 12): the flat silo's walls keep their slots and order (the golden
// hashes in determinism_test.cpp pin their bits); a segment wall's nearest point, sign and corners by
// hand; a hopper's open width; a sphere pressed into an inclined wall feels the same Hertz force as one
// pressed as deep into a side wall, along the incline's normal; a sphere released on the incline slides
// down and leaves through the outlet; and a hopper's checkpoint names its walls and continues bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/checkpoint_io.h"
#include "sim/walls/segment_wall.h"
#include "sim/walls/wall_list.h"
#include "sim_test_helpers.h"

namespace silo::sim {
namespace {

using testing::Body;
using testing::box_config;
using testing::make_engine;

SimConfig hopper_config() {
  SimConfig c = box_config();  // 20 m wide, D = 4 m: the outlet's edges at x = 8 and 12
  c.height_m = 40;              // the wedge is 13.9 m high
  c.hopper_half_angle_deg = 30;
  return c;
}

TEST(WallList, TheFlatSiloKeepsItsFiveSlotsInTheirOrder) {
  const WallList w(box_config());
  EXPECT_EQ(w.slot_ids(), (std::vector<std::string>{"left", "right", "front", "back", "floor"}));
  ASSERT_EQ(w.size(), 3u);  // front and back are the vectorised loop's
  EXPECT_EQ(w.wall(0).id(), "left");
  EXPECT_EQ(w.slot(0), kSlotLeft);
  EXPECT_EQ(w.wall(1).id(), "right");
  EXPECT_EQ(w.wall(2).id(), "floor");
  EXPECT_EQ(w.slot(2), kSlotFloor);
  EXPECT_EQ(w.edge_bits(), 0b10011);
  EXPECT_FALSE(w.has_hopper());
  // The side walls' distances are exactly x and W − x (the arithmetic the hashes were pinned with).
  EXPECT_EQ(w.wall(0).nearest(0.3, 5.0, true).distance, 0.3);
  EXPECT_EQ(w.wall(1).nearest(19.7, 5.0, true).distance, 20.0 - 19.7);
  // The floor: straight below, or the nearer outlet edge once the plug is out.
  EXPECT_EQ(w.wall(2).nearest(9.0, 0.4, true).distance, 0.4);
  const WallPoint c = w.wall(2).nearest(8.3, 0.4, false);
  EXPECT_NEAR(c.distance, 0.5, 1e-12);
  EXPECT_NEAR(c.nx, 0.6, 1e-12);
  EXPECT_NEAR(c.ny, 0.8, 1e-12);
  EXPECT_EQ(w.open_width_m(0.5), 20.0);
}

TEST(SegmentWall, NearestPointSignAndCornersByHand) {
  // From (0, 0) to (4, 0), inside above (n = +y).
  const SegmentWall s("s", 0, 0, 4, 0, 0, 1);
  WallPoint p = s.nearest(1.5, 0.25, false);
  EXPECT_DOUBLE_EQ(p.distance, 0.25);
  EXPECT_DOUBLE_EQ(p.ny, 1.0);
  p = s.nearest(1.5, -0.25, false);  // behind: outside, and pushed back in
  EXPECT_DOUBLE_EQ(p.distance, -0.25);
  EXPECT_DOUBLE_EQ(p.ny, 1.0);
  p = s.nearest(4.3, 0.4, false);  // beyond the end: the corner (4, 0), distance 0.5 along (0.6, 0.8)
  EXPECT_DOUBLE_EQ(p.distance, 0.5);
  EXPECT_DOUBLE_EQ(p.nx, 0.6);
  EXPECT_DOUBLE_EQ(p.ny, 0.8);
}

TEST(WallList, AHoppersWedgeNarrowsTheSiloToTheOutlet) {
  const SimConfig c = hopper_config();
  const WallList w(c);
  const double h = 8.0 / std::tan(M_PI / 6);  // (W − D)/2 / tan 30°
  EXPECT_NEAR(w.hopper_height_m(), h, 1e-12);
  EXPECT_EQ(w.slot_ids().size(), 7u);
  EXPECT_EQ(w.slot_ids()[5], "hopper_left");
  EXPECT_NEAR(w.open_width_m(0.0), 4.0, 1e-9);
  EXPECT_NEAR(w.open_width_m(0.5 * h), 12.0, 1e-9);
  EXPECT_NEAR(w.open_width_m(h + 1), 20.0, 1e-9);
  // Behind the left incline (below its line) a centre is outside the silo.
  EXPECT_NE(w.behind(4.0, 1.0, false), nullptr);
  EXPECT_EQ(w.behind(10.0, 1.0, false), nullptr);
  // Once the plug is out the floor is gone: the outlet is open down to the inclines' ends. A sphere
  // falling past an edge lies beyond the incline line's extension, and is not behind it.
  EXPECT_EQ(w.behind(10.0, -0.5, false), nullptr);
  EXPECT_EQ(w.behind(8.2, -0.8, false), nullptr);   // in the hole, beyond the left line's extension (x = 8.46 there)
  EXPECT_EQ(w.behind(11.8, -0.8, false), nullptr);
  EXPECT_NE(w.behind(7.0, -0.2, false), nullptr);   // under the floor beside the outlet: outside
}

// F = k_n sqrt(R δ) δ along the normal for a sphere at rest (no damping, no tangential part).
TEST(HopperWall, ASpherePressedIntoTheInclineFeelsTheSideWallsForceAlongItsNormal) {
  const SimConfig c = hopper_config();
  const double R = c.radius_m(), delta = 0.01, h = 8.0 / std::tan(M_PI / 6);
  // The left incline from (8, 0) to (0, h), n = (h, 8)/|.|; a centre at distance R − δ from it.
  const double len = std::hypot(h, 8.0), nx = h / len, ny = 8.0 / len;
  const double px = 4.0 + (R - delta) * nx, py = 0.5 * h + (R - delta) * ny;  // (4, h/2) is on the line
  Engine on_incline = make_engine(c, {{px, py, 0.55}});
  Engine on_side = make_engine(box_config(), {{R - delta, 10.0, 0.55}});
  const double f_incline_x = on_incline.particles().fx[0], f_incline_y = on_incline.particles().fy[0];
  const double f_side = on_side.particles().fx[0];
  EXPECT_GT(f_side, 0.0);
  EXPECT_NEAR(std::hypot(f_incline_x, f_incline_y), f_side, 1e-9 * f_side);
  EXPECT_NEAR(f_incline_x / f_side, nx, 1e-9);
  EXPECT_NEAR(f_incline_y / f_side, ny, 1e-9);
  // The right incline, its mirror image x -> W − x.
  Engine on_right = make_engine(c, {{20.0 - px, py, 0.55}});
  EXPECT_NEAR(on_right.particles().fx[0], -f_incline_x, 1e-9 * f_side);
  EXPECT_NEAR(on_right.particles().fy[0], f_incline_y, 1e-9 * f_side);
}

// Under gravity, on a wall 60° from the horizontal with μ = 0.5 < tan 60°, a sphere slides and rolls
// down to the outlet and leaves.
TEST(HopperWall, ASphereReleasedOnTheInclineLeavesThroughTheOutlet) {
  SimConfig c = hopper_config();
  c.gravity_g = 1;
  const double R = c.radius_m(), h = 8.0 / std::tan(M_PI / 6);
  const double len = std::hypot(h, 8.0), nx = h / len, ny = 8.0 / len;
  for (double side : {1.0, -1.0}) {  // the left incline, then the right one
    Engine e = make_engine(c, {{10.0 + side * (-6.0 + R * nx), 0.5 * h + R * ny, 0.55}}, true);
    for (int k = 0; k < 400 && e.exits().empty(); ++k) e.step(100);
    ASSERT_EQ(e.exits().size(), 1u) << side;
    EXPECT_LT(e.max_overlap_seen(), 0.05) << side;
  }
}

TEST(HopperWall, AHoppersCheckpointNamesItsWallsAndContinuesBitForBit) {
  SimConfig c = hopper_config();
  c.gravity_g = 1;
  c.count = 120;
  c.height_m = 40;
  Engine a(c);
  a.step(400);
  const Checkpoint cp = a.checkpoint();
  EXPECT_EQ(cp.wall_ids, WallList(c).slot_ids());
  EXPECT_EQ(cp.wall_history.size(), cp.tag.size() * 7 * 3);
  // Through the settled-packing cache's file: the names come back with the histories.
  const std::string file = ::testing::TempDir() + "/hopper_checkpoint.bin";
  write_checkpoint_binary(file, cp);
  Checkpoint back;
  ASSERT_TRUE(read_checkpoint_binary(file, back));
  EXPECT_EQ(back.wall_ids, cp.wall_ids);
  EXPECT_EQ(back.wall_history, cp.wall_history);
  Engine b(c, back);
  a.step(300);
  b.step(300);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  // A flat silo's checkpoint names no walls (its layout is the one from before the list).
  Engine flat(box_config());
  EXPECT_TRUE(flat.checkpoint().wall_ids.empty());
  write_checkpoint_binary(file, flat.checkpoint());
  ASSERT_TRUE(read_checkpoint_binary(file, back));
  EXPECT_TRUE(back.wall_ids.empty());
  // A checkpoint that holds histories of a wall the scene does not have is refused, naming it.
  Checkpoint odd = cp;
  odd.wall_ids[5] = "chute";
  EXPECT_THROW(Engine(c, odd), SimError);
}

}  // namespace
}  // namespace silo::sim
