// Determinism contract: the same scene gives the same state hash with 1 and 2 threads, and with
// or without spatial re-sorting (a particle's identity is its tag, not its index).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "sim/checkpoint_io.h"
#include "sim_test_helpers.h"

namespace silo::sim {
namespace {

// The small silo of these tests, settled and opened, threads on even for its size.
std::unique_ptr<Engine> opened_small_silo(int threads, int sort_every) {
  SimConfig c = testing::small_silo_config();
  c.threads = threads;
  c.sort_every_rebuilds = sort_every;
  c.count = 300;
  c.settle_max_time_s = 0.15;
  c.settle_extension = 0;  // the cap ends this short settle (the golden hash pins it so)
  auto e = std::make_unique<Engine>(c);
  e->set_parallel_threshold(1);
  settle(*e);
  open_and_reset(*e);
  return e;
}

std::uint64_t run_small_silo(int threads, int sort_every) {
  const auto owned = opened_small_silo(threads, sort_every);
  Engine& e = *owned;
  e.step(5000);  // 0.5 s of flow: rebuilds, re-sorts and particles leaving
  EXPECT_GT(e.neighbours().builds, 5);
  EXPECT_GT(e.exits().size(), 0u);
  return e.state_hash();
}

TEST(Determinism, SameHashWithOneAndTwoThreads) {
  EXPECT_EQ(run_small_silo(1, 20), run_small_silo(2, 20));
}

// The run's thread tuner (app/run/thread_tuner.h) changes the count between steps: 2, then 1, then
// 2 again, and the end state is the fixed count's.
TEST(Determinism, ChangingTheThreadCountMidRunLeavesTheResultUnchanged) {
  const auto owned = opened_small_silo(2, 20);
  Engine& e = *owned;
  e.step(1000);
  e.set_threads(1);
  e.step(1500);
  e.set_threads(0);  // all cores
  e.step(2500);
  EXPECT_EQ(e.state_hash(), run_small_silo(2, 20));
}

// The golden value (as Box2D's determinism test pins one): the recorded end state of this run. A
// change that must move it (a new contact law, another summation order) updates it and says why.
TEST(Determinism, SmallSiloEndsInTheGoldenState) {
  const std::uint64_t h = run_small_silo(1, 20);
  std::printf("small silo: %016llx\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, 0x89e215b598f6585aull);
}

TEST(Determinism, ReSortingLeavesTheResultUnchanged) {
  const std::uint64_t sorted_often = run_small_silo(2, 1);
  EXPECT_EQ(sorted_often, run_small_silo(2, 0));
  EXPECT_EQ(sorted_often, run_small_silo(2, 7));
}

// A run of 2n steps and a run of n steps that is checkpointed, restored and run n more agree.
TEST(Determinism, CheckpointResumeGivesTheSameState) {
  SimConfig c = testing::small_silo_config();
  c.count = 300;
  c.settle_max_time_s = 0.15;
  Engine a(c);
  settle(a);
  open_and_reset(a);
  a.step(1500);
  const Checkpoint cp = a.checkpoint();
  const std::string path = ::testing::TempDir() + "/silo_resume.bin";
  write_checkpoint_binary(path, cp);
  a.step(1500);
  Checkpoint back;
  ASSERT_TRUE(read_checkpoint_binary(path, back));
  Engine b(c, back);
  b.step(1500);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.exits().size(), b.exits().size());
}

}  // namespace
}  // namespace silo::sim

namespace silo::sim {
namespace {
// The kernels use one radius and one mass: a checkpoint whose particle has another radius is refused
// with the particle named, and the unchanged checkpoint loads.
TEST(Checkpoint, AnotherRadiusIsRefusedWithTheParticleNamed) {
  SimConfig c = testing::small_silo_config();
  c.count = 50;
  Engine a(c);
  Checkpoint cp = a.checkpoint();
  EXPECT_NO_THROW(Engine(c, cp));
  cp.radius[7] *= 1.1;
  try {
    Engine b(c, cp);
    FAIL() << "a checkpoint with another radius was accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("particle " + std::to_string(cp.tag[7])), std::string::npos) << e.what();
  }
}
}  // namespace
}  // namespace silo::sim
