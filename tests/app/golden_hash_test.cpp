// Golden state hashes (as Box2D's determinism test pins one): a scene, settled and run for a fixed
// number of flow steps, must end in exactly the recorded state. A change that moves a bit of any
// scene fails here; one that must (a new contact law, another summation order) updates the values
// and says why in its commit. The hashes are thread-count and memory-order independent
// (tests/sim/determinism_test.cpp), so one value holds on any machine with IEEE doubles and the
// same compiler flags.
//
// To keep each test to a few seconds on CI's two cores the scenes are reduced by overrides: fewer
// particles and a short settle cap (the settled state is then whatever the cap leaves, still
// deterministic; protocol.settle_extension = 0, so the cap ends the settle instead of the low-drag
// extension that an unconverged settle otherwise gets, docs/engine.md), and a few hundred flow steps. The settled hash is pinned too, so a failure says
// whether the settling or the flow moved.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/scene_file.h"
#include "sim/engine.h"
#include "sim/protocol.h"

namespace silo::app {
namespace {

struct Hashes {
  std::uint64_t settled, flowed;
};

Hashes run_scene(const std::string& file, const std::vector<std::string>& overrides, int flow_steps) {
  const Scene scene = load_scene(std::string(SILO_SOURCE_DIR) + "/" + file, overrides);
  sim::Engine e(scene.sim);
  sim::settle(e);
  Hashes h{e.state_hash(), 0};
  sim::open_and_reset(e);
  e.step(flow_steps);
  h.flowed = e.state_hash();
  std::printf("%s: settled %016llx, after %d flow steps %016llx\n", file.c_str(), static_cast<unsigned long long>(h.settled),
              flow_steps, static_cast<unsigned long long>(h.flowed));
  return h;
}

// The built-in default scene (contact time-step rule, mixed precision), 600 of its 4000 spheres.
TEST(GoldenHash, DefaultScene) {
  const Hashes h = run_scene("assets/scenes/default.toml", {"particles.count=600", "protocol.settle_max_time_s=0.3", "protocol.settle_extension=0"}, 400);
  EXPECT_EQ(h.settled, 0x2800be29dc8bc63full);
  EXPECT_EQ(h.flowed, 0x74578653a006a228ull);
}

// The hard cases of PHYSICS.md at 20 g, 300 of their 1500 spheres.
TEST(GoldenHash, HardSoftTwentyG) {
  const Hashes h = run_scene("assets/scenes/hard_soft_20g.toml", {"particles.count=300", "protocol.settle_max_time_s=0.3", "protocol.settle_extension=0"}, 400);
  EXPECT_EQ(h.settled, 0xa023cabf84c2daa4ull);
  EXPECT_EQ(h.flowed, 0x32f58931415c6d8bull);
}

TEST(GoldenHash, HardStiffTwentyG) {
  const Hashes h = run_scene("assets/scenes/hard_stiff_20g.toml", {"particles.count=300", "protocol.settle_max_time_s=0.3", "protocol.settle_extension=0"}, 400);
  EXPECT_EQ(h.settled, 0xb2db6792ada0fda6ull);
  EXPECT_EQ(h.flowed, 0x848f3e312eb427fdull);
}

// The paper scene (30,000 spheres, fixed dt = 1e-4 s), barely settled (0.02 s from its lattice) and 300
// flow steps: the scene the wall list had to leave bit for bit (issue 12; the old and new binaries'
// silo run of the same protocol both end in 0d29590cee5a9951).
TEST(GoldenHash, PaperScene) {
  const Hashes h = run_scene("assets/scenes/paper.toml", {"protocol.settle_max_time_s=0.02", "protocol.settle_extension=0"}, 300);
  EXPECT_EQ(h.settled, 0x855049f634286841ull);
  EXPECT_EQ(h.flowed, 0x0d29590cee5a9951ull);
}

// The hopper (issue 12: the first scene of the wall list that the flat silo does not have), 600 spheres
// in a silo 60 m high: the inclined walls and their corners pinned from their first commit.
TEST(GoldenHash, Hopper) {
  const Hashes h = run_scene("assets/scenes/hopper.toml",
                             {"particles.count=600", "silo.height_m=60", "protocol.settle_max_time_s=0.3", "protocol.settle_extension=0"}, 400);
  EXPECT_EQ(h.settled, 0x1b2218fe1d0e0e1eull);
  EXPECT_EQ(h.flowed, 0xe61ef46d171a707full);
}

}  // namespace
}  // namespace silo::app
