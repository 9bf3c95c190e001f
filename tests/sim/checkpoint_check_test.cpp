// Checkpoints from files are checked before the engine indexes with them (sim/checkpoint_check.h),
// and the binary form carries a checksum (sim/checkpoint_io.h): each kind of damage that crashed or
// silently changed a run under ASan (issue 15: a pair tag of 1e9, short arrays, flipped bytes) is
// refused with the field and the particle named; the untouched checkpoint still loads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "sim/checkpoint_io.h"
#include "sim/neighbor_list.h"
#include "sim_test_helpers.h"

namespace silo::sim {
namespace {

struct Flowing {
  SimConfig cfg;
  Checkpoint cp;
};

// A small silo after 0.6 s of flow: contacts (pair histories) and exits present.
const Flowing& flowing() {
  static const Flowing f = [] {
    Flowing x;
    x.cfg = testing::small_silo_config();
    x.cfg.count = 300;
    x.cfg.settle_max_time_s = 0.15;
    Engine e(x.cfg);
    settle(e);
    open_and_reset(e);
    e.step(6000);
    x.cp = e.checkpoint();
    return x;
  }();
  return f;
}

// The engine refuses cp with a SimError whose message contains `words`.
void expect_refused(const Checkpoint& cp, const std::string& words) {
  try {
    Engine e(flowing().cfg, cp);
    ADD_FAILURE() << "accepted; expected a refusal with '" << words << "'";
  } catch (const SimError& err) {
    EXPECT_NE(std::string(err.what()).find(words), std::string::npos) << err.what();
  }
}

}  // namespace

TEST(CheckpointCheck, TheUntouchedCheckpointLoads) {
  const Flowing& f = flowing();
  ASSERT_GT(f.cp.pair_tag_a.size(), 10u);
  ASSERT_GT(f.cp.exit_tag.size(), 0u);
  EXPECT_NO_THROW(Engine(f.cfg, f.cp));
}

TEST(CheckpointCheck, EachDamageIsRefusedWithWhatIsWrong) {
  const Checkpoint& good = flowing().cp;
  {
    Checkpoint c = good;
    c.pair_tag_b[3] = 1000000000;  // the tampered pair tag that segfaulted the neighbour list
    expect_refused(c, "pair 3 refers to tag 1000000000");
  }
  {
    Checkpoint c = good;
    c.x.pop_back();
    expect_refused(c, "x holds");
  }
  {
    Checkpoint c = good;
    c.wall_history.resize(3);
    expect_refused(c, "wall_history holds 3 values");
  }
  {
    Checkpoint c = good;
    c.pair_history.pop_back();
    expect_refused(c, "the pair arrays disagree");
  }
  {
    Checkpoint c = good;
    c.vy[7] = std::numeric_limits<double>::quiet_NaN();
    expect_refused(c, "particle tag " + std::to_string(c.tag[7]) + " has a non-finite value");
  }
  {
    Checkpoint c = good;
    c.tag[5] = c.tag[4];
    expect_refused(c, "tags not strictly increasing at particle 5");
  }
  {
    Checkpoint c = good;
    c.exit_tag[0] = c.tag[0];
    expect_refused(c, "is both in the silo and among the exits");
  }
  {
    Checkpoint c = good;
    c.tag.back() = -3;
    expect_refused(c, "tag -3");
  }
  {
    Checkpoint c = good;
    c.x[2] = 1e6;
    expect_refused(c, "outside the silo's walls");
  }
  {
    Checkpoint c = good;
    std::swap(c.pair_tag_a[0], c.pair_tag_b[0]);
    expect_refused(c, "the first must be below the second");
  }
}

// Found by fuzz/fuzz_checkpoint.cpp: finite but impossible numbers passed the checks, then the first
// steps overflowed (a velocity of 1e150 m/s, a stored force of 1.35e29 N, a wall history of 1e236 m)
// and threw the cell grid's int conversion out of range (UBSan).
TEST(CheckpointCheck, ImpossibleMagnitudesAreRefused) {
  const Checkpoint& good = flowing().cp;
  {
    Checkpoint c = good;
    c.vx[4] = 1e150;
    expect_refused(c, "moves at 1e+150 m/s");
  }
  {
    Checkpoint c = good;
    c.fy[14] = 1.35e29;
    expect_refused(c, "carries a force of 1.35e+29 N");
  }
  {
    Checkpoint c = good;
    c.tz[2] = -1e40;
    expect_refused(c, "carries a torque");
  }
  {
    Checkpoint c = good;
    c.wall_history[11] = -9.1e192;
    expect_refused(c, "has a wall history of -9.1e+192 m");
  }
  {
    Checkpoint c = good;
    c.pair_history[4] = 1e300;
    expect_refused(c, "impossible history");
  }
  {
    Checkpoint c = good;
    c.wz[3] = 1e200;
    expect_refused(c, "spins at");
  }
}

TEST(CellGrid, ACentreFarOutsideTheGridMapsToAnEdgeCell) {
  CellGrid g;
  g.setup(0, 10, 0, 20, 1.2);
  for (double y : {-1e300, -5.0, 1e150, 1e300})
    for (double x : {-1e300, 3.0, 1e300}) {
      const int c = g.cell_of(x, y);
      EXPECT_GE(c, 0);
      EXPECT_LT(c, g.nx * g.ny);
    }
  EXPECT_EQ(g.cell_of(1e300, 1e300), g.nx * g.ny - 1);
  EXPECT_EQ(g.cell_of(-1e300, -1e300), 0);
}

TEST(CheckpointIo, AFlippedByteFailsTheChecksumAndSaysSo) {
  const std::string path = ::testing::TempDir() + "/silo_checksum.bin";
  write_checkpoint_binary(path, flowing().cp);
  Checkpoint back;
  std::string why;
  ASSERT_TRUE(read_checkpoint_binary(path, back, &why)) << why;
  EXPECT_EQ(back.x, flowing().cp.x);
  // Flip one bit in the middle of the positions.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(4000);
    char b = 0;
    f.read(&b, 1);
    b ^= 0x10;
    f.seekp(4000);
    f.write(&b, 1);
  }
  EXPECT_FALSE(read_checkpoint_binary(path, back, &why));
  EXPECT_NE(why.find("checksum"), std::string::npos) << why;
  // Truncated, and absent.
  std::filesystem::resize_file(path, 100);
  EXPECT_FALSE(read_checkpoint_binary(path, back, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_FALSE(read_checkpoint_binary(path + ".none", back, &why));
  EXPECT_EQ(why, "absent");
}

}  // namespace silo::sim
