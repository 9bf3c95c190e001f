// End-to-end tests of `silo accuracy` on the tiny scene (a few seconds of wall time): the JSON is
// written and says what the command measured; a refused rung is reported, not fatal.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;

const nlohmann::json* rung(const nlohmann::json& j, const std::string& name) {
  for (const auto& r : j["rungs"])
    if (r["name"] == name) return &r;
  return nullptr;
}

TEST(AccuracyCli, ReferenceReplicaAnd2d) {
  const std::string out = fresh_dir("cli-accuracy");
  const Result r = run_silo("accuracy " + tiny() + " --rungs reference,replica,2d --drain 1.5 --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("recommended fidelity for tiny"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(out + "/accuracy.json"));
  EXPECT_TRUE(fs::exists(out + "/accuracy.png"));
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".partial") << e.path();
  std::ifstream f(out + "/accuracy.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["scene"], "tiny");
  EXPECT_DOUBLE_EQ(j["drain_time_s"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["allowed_relative_errors"]["discharge_rate"].get<double>(), 0.02);
  ASSERT_EQ(j["rungs"].size(), 3u);
  const nlohmann::json* ref = rung(j, "reference");
  const nlohmann::json* rep = rung(j, "replica");
  const nlohmann::json* two = rung(j, "2d");
  ASSERT_TRUE(ref && rep && two);
  ASSERT_TRUE((*ref)["available"].get<bool>());
  EXPECT_DOUBLE_EQ((*ref)["speedup"].get<double>(), 1.0);
  EXPECT_EQ((*ref)["steps"], 15000);  // 1.5 s at the scene's 1e-4 s
  // The reference against itself: every resolved error is exactly zero.
  for (const auto& [k, e] : (*ref)["relative_errors"].items()) {
    if (!e["value"].is_null()) {
      EXPECT_EQ(e["value"].get<double>(), 0.0) << k;
    }
  }
  EXPECT_FALSE((*ref)["relative_errors"]["discharge_rate"]["value"].is_null())
      << (*ref)["relative_errors"]["discharge_rate"].dump();
  EXPECT_TRUE((*ref)["within_allowed"].get<bool>());
  // The replica does the same work: its speed-up is 1 within the noise of a shared machine.
  ASSERT_TRUE((*rep)["available"].get<bool>());
  EXPECT_GT((*rep)["speedup"].get<double>(), 0.5);
  EXPECT_LT((*rep)["speedup"].get<double>(), 2.0);
  EXPECT_GT((*rep)["particle_steps_per_s"].get<double>(), 0.0);
  // Strict 2D is a different model: a real, nonzero discharge error.
  ASSERT_TRUE((*two)["available"].get<bool>()) << (*two)["unavailable_reason"];
  const auto& d2 = (*two)["relative_errors"]["discharge_rate"];
  ASSERT_FALSE(d2["value"].is_null()) << d2.dump();
  EXPECT_GT(d2["value"].get<double>(), 0.0);
  EXPECT_TRUE(std::isfinite(d2["value"].get<double>()));
  EXPECT_EQ((*two)["overrides"][0], "model.dimension=2d");
}

TEST(AccuracyCli, RefusedRungIsReportedAndTheOthersGoOn) {
  // A sample interval of 2e-4 s is shorter than the contact rule's step (~4e-4 s for E = 1e5 Pa at 1 g),
  // so validation refuses the contact_dt rung; the reference (dt 1e-4 s) runs.
  const std::string out = fresh_dir("cli-accuracy-refused");
  const Result r = run_silo("accuracy " + tiny() + " --set output.sample_interval_s=2e-4 --rungs contact_dt,mixed --drain 0.2 --out " +
                            out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("contact_dt        not available: "), std::string::npos) << r.output;
  std::ifstream f(out + "/accuracy.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  ASSERT_EQ(j["rungs"].size(), 3u);
  EXPECT_TRUE((*rung(j, "reference"))["available"].get<bool>());
  const nlohmann::json& c = *rung(j, "contact_dt");
  EXPECT_FALSE(c["available"].get<bool>());
  EXPECT_FALSE(c["within_allowed"].get<bool>());
  EXPECT_NE(c["unavailable_reason"].get<std::string>().find("output.sample_interval_s"), std::string::npos) << c.dump();
  // Mixed precision: refused by validation until the engine has it, then a real rung. Either way, reported.
  const nlohmann::json& m = *rung(j, "mixed");
  if (!m["available"].get<bool>()) {
    EXPECT_NE(m["unavailable_reason"].get<std::string>().find("model.precision"), std::string::npos) << m.dump();
  }
  EXPECT_NE(j["recommended"]["rung"], "contact_dt");  // a refused rung is never recommended
}

TEST(AccuracyCli, UnknownRungIsAnError) {
  const Result r = run_silo("accuracy " + tiny() + " --rungs reference,3d --quiet --out " + fresh_dir("cli-accuracy-unknown"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--rungs: unknown rung '3d'"), std::string::npos) << r.output;
}

}  // namespace
