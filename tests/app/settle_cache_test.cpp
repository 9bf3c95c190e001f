// The settled-packing cache keeps the truth (app/packing_cache.h): a packing is stored with its
// settle record and read back with it, a packing without one is settled afresh, and a settle that
// ended above its KE target is a warning in the run and in summary.json, fresh or from the cache.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/packing_cache.h"
#include "app/progress.h"
#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo;

sim::SimConfig small(double cap_s, double ke_j) {
  sim::SimConfig c;
  c.count = 150;
  c.width_m = 10;
  c.height_m = 40;
  c.outlet_width_m = 4;
  c.threads = 1;
  c.settle_max_time_s = cap_s;
  c.settle_ke_per_particle_j = ke_j;
  c.settle_extension = 0;
  return c;
}

class SettleCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/settle-cache-" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    setenv("SILO_CACHE_DIR", dir_.c_str(), 1);
  }
  std::string dir_;
  app::Progress quiet{true};
};

TEST_F(SettleCache, ADamagedEntryIsRemovedAndSettledAgainToTheSamePacking) {
  // A flipped byte in the cached packing fails its checksum: it is not used, it is removed, the
  // scene is settled again (to the same state as the first time), and the new entry loads.
  const sim::SimConfig c = small(0.05, 1e-3);
  const app::Prepared fresh = app::prepare_settled(c, quiet);
  ASSERT_FALSE(fresh.from_cache);
  {
    std::fstream f(fresh.cache_file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(2000);
    char b = 0;
    f.read(&b, 1);
    b ^= 0x01;
    f.seekp(2000);
    f.write(&b, 1);
  }
  app::Progress loud{false};
  ::testing::internal::CaptureStderr();
  const app::Prepared again = app::prepare_settled(c, loud);
  const std::string said = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(again.from_cache);
  EXPECT_NE(said.find("is unusable (checksum mismatch (damaged)); removed, settling afresh"), std::string::npos) << said;
  EXPECT_EQ(again.engine->state_hash(), fresh.engine->state_hash());
  const app::Prepared third = app::prepare_settled(c, quiet);
  EXPECT_TRUE(third.from_cache);
  EXPECT_EQ(third.engine->state_hash(), fresh.engine->state_hash());
}

TEST_F(SettleCache, UnconvergedPackingReadsBackUnconvergedWithItsWarning) {
  const sim::SimConfig c = small(0.05, 1e-9);
  const app::Prepared fresh = app::prepare_settled(c, quiet);
  ASSERT_FALSE(fresh.from_cache);
  EXPECT_FALSE(fresh.settle.converged);
  ASSERT_EQ(fresh.warnings.size(), 1u);
  EXPECT_NE(fresh.warnings[0].find("settle did not converge"), std::string::npos) << fresh.warnings[0];
  EXPECT_TRUE(fs::exists(app::settle_record_path(fresh.cache_file)));

  const app::Prepared cached = app::prepare_settled(c, quiet);
  ASSERT_TRUE(cached.from_cache);
  EXPECT_FALSE(cached.settle.converged);
  EXPECT_EQ(cached.settle.settle_steps, fresh.settle.settle_steps);
  EXPECT_DOUBLE_EQ(cached.settle.settle_time_s, fresh.settle.settle_time_s);
  EXPECT_DOUBLE_EQ(cached.settle.ke_per_particle_j, fresh.settle.ke_per_particle_j);
  EXPECT_EQ(cached.warnings, fresh.warnings);
  EXPECT_EQ(cached.engine->state_hash(), fresh.engine->state_hash());
}

TEST_F(SettleCache, ConvergedPackingReadsBackConverged) {
  const sim::SimConfig c = small(10, 1e-3);
  const app::Prepared fresh = app::prepare_settled(c, quiet);
  ASSERT_TRUE(fresh.settle.converged);
  EXPECT_TRUE(fresh.warnings.empty());
  const app::Prepared cached = app::prepare_settled(c, quiet);
  ASSERT_TRUE(cached.from_cache);
  EXPECT_TRUE(cached.settle.converged);
  EXPECT_EQ(cached.settle.settle_steps, fresh.settle.settle_steps);
  EXPECT_TRUE(cached.warnings.empty());
}

TEST_F(SettleCache, PackingWithoutItsRecordIsSettledAfresh) {
  const sim::SimConfig c = small(0.05, 1e-9);
  const app::Prepared fresh = app::prepare_settled(c, quiet);
  fs::remove(app::settle_record_path(fresh.cache_file));  // an older silo's cache: the .bin alone
  const app::Prepared again = app::prepare_settled(c, quiet);
  EXPECT_FALSE(again.from_cache);
  EXPECT_FALSE(again.settle.converged);
  EXPECT_EQ(again.engine->state_hash(), fresh.engine->state_hash());
  EXPECT_TRUE(fs::exists(app::settle_record_path(fresh.cache_file)));  // rewritten
}

TEST_F(SettleCache, RecordRoundTrip) {
  sim::SettleResult r;
  r.converged = false;
  r.extended = true;
  r.settle_steps = 12345;
  r.settle_time_s = 1.2345;
  r.ke_per_particle_j = 8.3e-5;
  const std::string path = dir_ + "/x.settle.json";
  fs::create_directories(dir_);
  app::write_settle_record(path, r);
  sim::SettleResult back;
  back.converged = true;
  ASSERT_TRUE(app::read_settle_record(path, back));
  EXPECT_FALSE(back.converged);
  EXPECT_TRUE(back.extended);
  EXPECT_EQ(back.settle_steps, 12345);
  EXPECT_DOUBLE_EQ(back.settle_time_s, 1.2345);
  EXPECT_DOUBLE_EQ(back.ke_per_particle_j, 8.3e-5);
  EXPECT_FALSE(app::read_settle_record(dir_ + "/absent.settle.json", back));
  EXPECT_EQ(app::settle_record_path("/c/settled-ab.bin"), "/c/settled-ab.settle.json");
}

// End to end: the tiny CLI scene stops at its 0.4 s cap above its target; summary.json says so in
// "warnings", on the fresh run and on the run from the cached packing.
TEST(SettleCli, UnconvergedSettleIsAWarningInTheSummary) {
  using namespace silo::test;
  const std::string out = fresh_dir("settle-cli");
  for (const std::string run : {"/a", "/b"}) {
    const Result r = run_silo("run " + tiny() + " --no-render --out " + out + run);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("warning: settle did not converge"), std::string::npos) << r.output;
    const nlohmann::json j = read_json(out + run + "/summary.json");
    EXPECT_FALSE(j["settle"]["converged"].get<bool>());
    if (run == "/b") EXPECT_TRUE(j["settle"]["from_cache"].get<bool>());  // (the CLI tests share one cache)
    bool found = false;
    for (const auto& w : j["warnings"]) found |= w.get<std::string>().find("settle did not converge") != std::string::npos;
    EXPECT_TRUE(found) << j["warnings"].dump();
  }
}

TEST(SettleCli, APackingBeyondHertzValidityIsAWarningFreshAndCached) {
  // Soft grains under strong gravity (E = 1e4, G = 10 on the tiny scene: max delta/R ~ 0.6 settled)
  // run, and say that Hertz is outside its validity with the measured max delta/R, whether the packing
  // was settled now or read from the cache (the engine's own once-only warning fired while settling,
  // before the run listened, and the summary had none). The stiff default (E = 1e5, G = 1) has none.
  using namespace silo::test;
  const std::string out = fresh_dir("settle-hertz");
  for (const std::string run : {"/a", "/b"}) {
    const Result r = run_silo("run " + tiny() + " --set E=1e4 --set G=10 --set protocol.drain_time_s=0.2 --no-render --out " + out + run);
    ASSERT_EQ(r.code, 0) << r.output;
    const nlohmann::json j = read_json(out + run + "/summary.json");
    std::string w;
    for (const auto& x : j["warnings"])
      if (x.get<std::string>().find("Hertz contact is outside its validity") != std::string::npos) w = x.get<std::string>();
    ASSERT_FALSE(w.empty()) << j["warnings"].dump();
    const double r_settled = std::stod(w.substr(w.find("delta/R = ") + 10));
    EXPECT_GT(r_settled, 0.1) << w;
    EXPECT_LE(r_settled, j["max_overlap_ratio"].get<double>() + 1e-3) << w;
  }
  const Result stiff = run_silo("run " + tiny() + " --set protocol.drain_time_s=0.2 --no-render --out " + out + "/stiff");
  ASSERT_EQ(stiff.code, 0) << stiff.output;
  EXPECT_EQ(read_json(out + "/stiff/summary.json")["warnings"].dump().find("Hertz"), std::string::npos);
}

}  // namespace
