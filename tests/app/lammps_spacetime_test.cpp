// silo analyze on a spacetime field that silo did not make: a LAMMPS recording of the paper scene's
// drain (tests/data/lammps/, bench/lammps/record_spacetime.sh). The file has no /scene: the scene
// values come from --youngs-modulus-pa, --gravity-g, --diameter-m (or their aliases), and without
// them the output says which defaults were assumed. At E = 1e4 and 1e7 (3 s each, cropped to the column
// and decimated by bench/lammps/crop_h5.py) the flow waves' speed is checked against what a person reads
// off the picture; at E = 1e5 (3 s) nothing resolves, and nothing impossible is reported.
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

namespace {
// The flow waves of a LAMMPS record: both speed estimators resolve and agree, c < c0, the speed inside the
// range read off the picture, and no impossible front of either kind.
// Returns the flow-wave report.
nlohmann::json expect_flow_speed_read_by_eye(const std::string& file, double e_pa, double lo, double hi) {
  const Result r = run_silo("analyze " + file + " --json --E " + std::to_string(e_pa) + " --G 1 --diameter-m 1 --D 15");
  EXPECT_EQ(r.code, 0) << r.output;
  if (r.output.find('{') == std::string::npos) return nullptr;
  const nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  const nlohmann::json& w = j["waves"];
  const double c0 = std::sqrt(e_pa);
  EXPECT_TRUE(w["speed_resolved"].get<bool>()) << w.dump(2);
  if (!w["speed_resolved"].get<bool>()) return w;
  EXPECT_TRUE(w["estimators_agree"].get<bool>());
  const double c = w["speed_m_per_s"].get<double>();
  EXPECT_GT(c, lo) << w.dump(2);
  EXPECT_LT(c, hi) << w.dump(2);
  EXPECT_LT(c, c0);
  expect_only_possible_fronts(w, c0, 15.0);
  expect_only_possible_fronts(j["waves_static"], c0, 15.0);
  return w;
}
}  // namespace

TEST(LammpsSpacetime, SoftPaperSceneFlowWavesBetweenTheZoneEdgeAndC0) {
  // E = 1e4, 3 s, every 10th sample (10 ms; the filters' windows keep their length in seconds at any
  // interval, run_wave_config.cpp; at the full 1 ms the slant stack (61 m/s) and the lag (36 m/s)
  // disagree on this short record, and the speed is refused). Read by eye on the zoomed anomaly
  // (0–60 m): the clearest feature is a chain of blue patches from (0.3 s, 6 m) to (1.35 s, 40 m),
  // 32 m/s: the flowing zone's rising edge, which the flow region leaves out by design; inside the zone
  // below it the red and blue streaks are too short to read a slope from. The estimators (41 and 35 m/s)
  // agree; the test asks for a flow-wave speed between the edge's and c0: 35–100 m/s. (This is the
  // weakest of the three records: no speed here is confirmed by eye.)
  expect_flow_speed_read_by_eye(std::string(SILO_SOURCE_DIR) + "/tests/data/lammps/paper_E1e4_G1_D15.h5", 1e4, 35, 100);
}

TEST(LammpsSpacetime, StiffPaperSceneFlowWavesAtTheSpeedAndFrequencySeen) {
  // E = 1e7, 10 s of drain recorded by LAMMPS at 1 ms, kept every 2nd sample (2 ms) as half floats
  // (bench/lammps/crop_h5.py --every 2 --float16; 2.6 MB). By eye on raw vy the dark bands cross the
  // whole column in about 0.8 s (e.g. from (2.7 s, 0) to (3.5 s, 420 m), 525 m/s), bending: steeper
  // low in the column than near the top. The minima of vy at fixed heights (smoothed 50 ms) come every
  // 0.94 s at 100 m, 1.04 s at 200 m and 1.14 s at 300 m. The estimators: c 507 ± 20 m/s (slant stack
  // 510, lag 480), f 0.98 ± 0.10 Hz (passages 1.00, autocorrelation 0.95); silo's own paper-scene
  // replicas at 10 s give 496 ± 25 m/s and 1.17 ± 0.12 Hz. The test asks both estimators of each to
  // resolve and agree, c in 400–650 m/s and f in 0.7–1.5 Hz.
  const std::string file = std::string(SILO_SOURCE_DIR) + "/tests/data/lammps/paper_E1e7_G1_D15.h5";
  const nlohmann::json w = expect_flow_speed_read_by_eye(file, 1e7, 400, 650);
  ASSERT_TRUE(w.is_object());
  ASSERT_TRUE(w["frequency_resolved"].get<bool>()) << w.dump(2);
  const double f = w["frequency_hz"].get<double>();
  EXPECT_GT(f, 0.7) << w.dump(2);
  EXPECT_LT(f, 1.5) << w.dump(2);
  EXPECT_TRUE(w["passage_frequency_resolved"].get<bool>());
  EXPECT_TRUE(w["spectral_frequency_resolved"].get<bool>());
}

TEST(LammpsSpacetime, MiddlePaperSceneFlowWavesAtTheSpeedAndFrequencySeen) {
  // E = 1e5, 10 s of drain recorded by LAMMPS at 1 ms on silo's settled packing (18 Dec 2026, 1830 s
  // wall on one rank), kept every 5th sample (5 ms; silo's rule is 6.3 ms at this c0) below 430 m as half
  // floats (bench/lammps/crop_h5.py --every 5 --top-m 430 --float16; 1.1 MB). By eye on raw vy: the
  // strongest dark band runs from (4.0 s, 150 m) to (6.3 s, 400 m), 109 m/s, and a later one from
  // (8.5 s, 150 m) to (9.9 s, 300 m), 107 m/s; at 150 m the bands pass at about 4.1, 6.3 and 8.5 s, one
  // every ~2.2 s (0.45 Hz). The estimators: c 107 ± 13 m/s (slant stack 109, lag 83), f 0.42 ± 0.03 Hz
  // (passages 0.419, autocorrelation 0.420); silo's own replicas of the scene at 10 s give 88 ± 7 m/s and
  // 0.42 ± 0.06 Hz. The test asks both estimators of each to resolve and agree, c in 80–140 m/s and f in
  // 0.3–0.6 Hz.
  const std::string file = std::string(SILO_SOURCE_DIR) + "/tests/data/lammps/paper_E1e5_G1_D15_10s.h5";
  const nlohmann::json w = expect_flow_speed_read_by_eye(file, 1e5, 80, 140);
  ASSERT_TRUE(w.is_object());
  ASSERT_TRUE(w["frequency_resolved"].get<bool>()) << w.dump(2);
  const double f = w["frequency_hz"].get<double>();
  EXPECT_GT(f, 0.3) << w.dump(2);
  EXPECT_LT(f, 0.6) << w.dump(2);
  EXPECT_TRUE(w["passage_frequency_resolved"].get<bool>());
  EXPECT_TRUE(w["spectral_frequency_resolved"].get<bool>());
}
