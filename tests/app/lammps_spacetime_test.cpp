// silo analyze on a spacetime field that silo did not make: a LAMMPS recording of the paper scene's
// drain (tests/data/lammps/, bench/lammps/record_spacetime.sh). The file has no /scene: the scene
// values come from --youngs-modulus-pa, --gravity-g, --diameter-m (or their aliases), and without
// them the output says which defaults were assumed. Only the derived numbers are checked here, not the
// wave speeds (the wave analysis is being rewritten; those assertions come with it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli_support.h"

namespace {

using silo::test::Result;
using silo::test::run_silo;

const std::string kFile = std::string(SILO_SOURCE_DIR) + "/tests/data/lammps/paper_E1e5_G1_D15.h5";

nlohmann::json analyze_json(const std::string& options) {
  const Result r = run_silo("analyze " + kFile + " --json " + options);
  EXPECT_EQ(r.code, 0) << r.output;
  const auto i = r.output.find('{');
  EXPECT_NE(i, std::string::npos) << r.output;
  return nlohmann::json::parse(r.output.substr(i == std::string::npos ? 0 : i));
}

TEST(LammpsSpacetime, AnalyzeUsesTheGivenSceneValues) {
  if (!std::filesystem::exists(kFile)) GTEST_SKIP() << kFile << " is not in the tree";
  const nlohmann::json j = analyze_json("--youngs-modulus-pa 1e5 --gravity-g 1 --diameter-m 1");
  ASSERT_TRUE(j.contains("derived")) << j.dump(2);
  EXPECT_NEAR(j["derived"]["c0_m_per_s"].get<double>(), std::sqrt(1e5), 1e-9);    // sqrt(E / rho), rho = 1
  EXPECT_NEAR(j["derived"]["gamma"].get<double>(), 9.8 / 1e5, 1e-12);             // rho G d / E
  EXPECT_NEAR(j["derived"]["grain_speed_m_per_s"].get<double>(), std::sqrt(2 * 9.8), 1e-9);
  EXPECT_GT(j["spacetime"]["columns"].get<int>(), 1000);
  EXPECT_EQ(j["spacetime"]["heights"].get<int>(), 700);
  // nothing of E, G, d was assumed; only the density note of a file without /scene remains
  for (const auto& n : j.value("notes", nlohmann::json::array())) EXPECT_EQ(n.get<std::string>().find("assumed"), std::string::npos) << n;
}

TEST(LammpsSpacetime, AliasesAndAssumedDefaultsAreSaid) {
  if (!std::filesystem::exists(kFile)) GTEST_SKIP() << kFile << " is not in the tree";
  // the --set aliases of the rest of the CLI: E and G (a different E must change c0)
  nlohmann::json j = analyze_json("--E 1e7 --G 2");
  EXPECT_NEAR(j["derived"]["c0_m_per_s"].get<double>(), std::sqrt(1e7), 1e-6);
  EXPECT_NEAR(j["derived"]["gravity_m_per_s2"].get<double>(), 19.6, 1e-9);
  const std::string notes = j["notes"].dump();
  EXPECT_NE(notes.find("--diameter-m"), std::string::npos) << notes;   // d was assumed, and said
  EXPECT_EQ(notes.find("--youngs-modulus-pa"), std::string::npos) << notes;
  // the text output says it too
  const Result r = run_silo("analyze " + kFile + " --E 1e4");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("c0 = 100 m/s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("note: no /scene in the file: assumed"), std::string::npos) << r.output;
}

}  // namespace

namespace {
// On a field silo did not make: no front that cannot exist, and no speed the estimators do not share.
void expect_only_possible_fronts(const nlohmann::json& w, double c0, double outlet_m) {
  for (const auto& f : w["fronts"]) {
    const double c = f["speed_m_per_s"].get<double>(), t = f["birth_time_s"].get<double>(), h = f["birth_height_m"].get<double>();
    EXPECT_GT(c, 0.0);
    EXPECT_LE(c, 1.2 * c0) << f.dump();
    EXPECT_LE(h, outlet_m + 1.2 * c0 * t + 1e-9) << "born beyond the outlet's reach: " << f.dump();
  }
  if (w["speed_resolved"].get<bool>()) {
    EXPECT_TRUE(w["estimators_agree"].get<bool>());
    EXPECT_LT(w["speed_m_per_s"].get<double>(), c0);
  } else {
    EXPECT_FALSE(w["speed_unresolved_reason"].get<std::string>().empty());
  }
}
}  // namespace

TEST(LammpsSpacetime, NoFrontThatCannotExist) {
  // The LAMMPS-recorded paper scene at E = 1e5 (3 s): every front of both kinds rises at 0 < c ≤ 1.2 c0
  // from inside the outlet's reach D + 1.2 c0 t, and a speed is given only where the two estimators
  // agree (on this record neither kind resolves one: the field shows no clean train of traces by eye
  // either, docs/analysis.md).
  if (!std::filesystem::exists(kFile)) GTEST_SKIP() << kFile << " is not in the tree";
  const nlohmann::json j = analyze_json("--E 1e5 --G 1 --D 15");
  const double c0 = std::sqrt(1e5);
  expect_only_possible_fronts(j["waves"], c0, 15.0);
  expect_only_possible_fronts(j["waves_static"], c0, 15.0);
}
