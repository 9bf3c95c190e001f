// The end-to-end golden: `silo run` of the tiny scene (settle, open, drain with sampling, frames and
// checkpoints) ends in a recorded state with the recorded discharge. See golden_hash_test.cpp for
// when to update it.
#include <gtest/gtest.h>

#include "cli_support.h"

namespace {

using namespace silo::test;

TEST(GoldenRun, TinySceneEndsInTheRecordedState) {
  const std::string out = fresh_dir("golden-run");
  const Result r = run_silo("run " + tiny() + " --no-render --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = read_json(out + "/summary.json");
  std::printf("tiny: state_hash %s, discharged %d\n", j["state_hash"].get<std::string>().c_str(),
              j["particles_discharged"].get<int>());
  EXPECT_EQ(j["state_hash"], "bed2530af289887f");
  EXPECT_EQ(j["particles_discharged"].get<int>(), 9);
}

}  // namespace
