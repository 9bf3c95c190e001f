// End to end (issue 3, issue 11): a small real run of the silo binary (tests/app/scenes/waves_small.toml,
// 1500 grains, ~15 s with settling, ~6 s from the cached packing). The flow waves (summary "waves",
// inside the flowing column): both whole-field speed estimators (slant stack, lag correlation) are
// resolved, below c0 = sqrt(E/rho) = 316 m/s, and agree within their errors,
//   |c_stack − c_lag| ≤ 2 sqrt(σ_stack² + σ_lag²),
// so the speed is given. The static front ("waves_static", above the flowing zone): the tracker finds
// fronts, each travelling up, their mean speed below c0. `silo analyze RUN.h5 --json` must report the
// same waves of both kinds as the run's summary.json.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "cli_support.h"

namespace {

using namespace silo::test;

std::string waves_scene() { return std::string(SILO_SOURCE_DIR) + "/tests/app/scenes/waves_small.toml"; }

TEST(WavesEndToEnd, FrontsRiseBelowC0AndTheEstimatorsAgree) {
  const std::string out = fresh_dir("waves-e2e");
  const Result r = run_silo("run " + waves_scene() + " --no-render --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(out + "/summary.json")) << "no summary.json";
  const nlohmann::json j = read_json(out + "/summary.json");
  const nlohmann::json& w = j["waves"];
  const nlohmann::json& ws = j["waves_static"];
  EXPECT_EQ(w["kind"], "flow");
  EXPECT_EQ(ws["kind"], "static_front");
  const double c0 = j["derived"]["c0_m_per_s"].get<double>();
  EXPECT_NEAR(c0, std::sqrt(1e5), 1e-6);
  // Static fronts found, every one travelling up, their mean speed below c0.
  ASSERT_GE(ws["n_fronts"].get<int>(), 1) << ws.dump(1);
  for (const auto& fr : ws["fronts"]) {
    EXPECT_GT(fr["speed_m_per_s"].get<double>(), 0.0);
    EXPECT_GT(fr["death_height_m"].get<double>(), fr["birth_height_m"].get<double>());
  }
  ASSERT_TRUE(ws["front_speed_resolved"].get<bool>());
  EXPECT_LT(ws["front_speed_m_per_s"].get<double>(), c0);
  // Both whole-field estimators resolved, below c0, and agreeing within twice their combined error.
  ASSERT_TRUE(w["slant_stack_speed_resolved"].get<bool>()) << w["slant_stack_speed_unresolved_reason"];
  ASSERT_TRUE(w["lag_speed_resolved"].get<bool>()) << w["lag_speed_unresolved_reason"];
  const double a = w["slant_stack_speed_m_per_s"].get<double>(), ea = w["slant_stack_speed_err_m_per_s"].get<double>();
  const double b = w["lag_speed_m_per_s"].get<double>(), eb = w["lag_speed_err_m_per_s"].get<double>();
  EXPECT_GT(a, 0.0);
  EXPECT_GT(b, 0.0);
  EXPECT_LT(a, c0);
  EXPECT_LT(b, c0);
  EXPECT_LE(std::abs(a - b), 2.0 * std::hypot(ea, eb)) << "slant " << a << " ± " << ea << ", lag " << b << " ± " << eb;
  EXPECT_TRUE(w["estimators_agree"].get<bool>());
  ASSERT_TRUE(w["speed_resolved"].get<bool>()) << w["speed_unresolved_reason"];
  EXPECT_LT(w["speed_over_c0"].get<double>(), 1.0);
  // The stored field gives the same waves.
  const Result an = run_silo("analyze " + out + "/run.h5 --json");
  ASSERT_EQ(an.code, 0) << an.output;
  const nlohmann::json ja = nlohmann::json::parse(an.output.substr(an.output.find('{')));
  EXPECT_EQ(ja["waves"], w);
  EXPECT_EQ(ja["waves_static"], j["waves_static"]);
}

}  // namespace
