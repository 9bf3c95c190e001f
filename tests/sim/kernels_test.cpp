// The pair kernel's shortcuts change no bit of the result: the idle blocks (pairs not in contact
// at the build, skipped while they stay apart, and left out of the per-particle sums), and the
// particle-major copy with its 8 x 8 transpose (sim/vec8.h).
#include <gtest/gtest.h>

#include "sim/vec8.h"
#include "sim_test_helpers.h"

namespace silo::sim {
namespace {

TEST(Vec8, TransposeSwapsRowsAndColumns) {
  Vec8 r[8];
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) r[a][b] = 10.0 * a + b;
  transpose8(r);
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) EXPECT_EQ(r[a][b], 10.0 * b + a) << a << ", " << b;
}

struct FlowRun {
  std::uint64_t hash;
  std::int64_t idle_blocks, idle_looks, builds;
};

FlowRun flow(bool idle_blocks, int threads) {
  SimConfig c = testing::small_silo_config();
  c.count = 600;
  c.threads = threads;
  c.settle_max_time_s = 0.15;
  Engine e(c);
  e.set_parallel_threshold(1);
  e.set_idle_blocks(idle_blocks);
  settle(e);
  open_and_reset(e);
  e.step(3000);  // 0.3 s of flow: contacts made and broken between builds
  return {e.state_hash(), e.neighbours().idle_block_count, e.neighbours().idle_block_looks, e.neighbours().builds};
}

TEST(PairKernel, IdleBlocksChangeNoBit) {
  const FlowRun with = flow(true, 2), without = flow(false, 2);
  EXPECT_EQ(with.hash, without.hash);
  EXPECT_EQ(without.idle_blocks, 0);
  // The shortcut was taken, and blocks that held no contact at a build met one before the next.
  EXPECT_GT(with.idle_blocks, 0);
  EXPECT_GT(with.idle_looks, 0);
  EXPECT_GT(with.builds, 3);
}

TEST(PairKernel, IdleBlocksOnOneThreadGiveTheSameBits) {
  EXPECT_EQ(flow(true, 1).hash, flow(false, 2).hash);
}

}  // namespace
}  // namespace silo::sim
