// End-to-end tests of the silo command line on a tiny scene (seconds): a full run writes its
// summary with the measurements; bad input exits non-zero with a clear message and leaves
// nothing half-written.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;

TEST(Cli, RunWritesSummaryWithMeasurements) {
  const std::string out = fresh_dir("cli-run");
  const Result r = run_silo("run " + tiny() + " --no-render --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream f(out + "/summary.json");
  ASSERT_TRUE(f) << "no summary.json";
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["scene"]["particles.count"], 300);
  EXPECT_EQ(j["steps"], 8000);  // 0.8 s at 1e-4 s
  EXPECT_NEAR(j["simulated_time_s"].get<double>(), 0.8, 1e-9);
  EXPECT_GT(j["particle_steps_per_s"].get<double>(), 0.0);
  // The outlet of 5 d drains this tiny silo: particles fall clear within 0.5 s of opening.
  EXPECT_GT(j["particles_discharged"].get<int>(), 0);
  EXPECT_EQ(j["particles_discharged"].get<int>() + j["particles_left"].get<int>(), 300);
  EXPECT_GT(j["max_overlap_ratio"].get<double>(), 0.0);
  EXPECT_TRUE(j.contains("discharge"));
  EXPECT_TRUE(j.contains("waves"));
  EXPECT_NE(j["waves"]["error_scope"].get<std::string>().find("--replicas"), std::string::npos);  // what the errors cover
  EXPECT_TRUE(j["derived"].contains("gamma"));
  // Which program made it: the version and the commit (12 hex digits, or "unknown" outside git).
  EXPECT_FALSE(j["silo_version"].get<std::string>().empty());
  EXPECT_FALSE(j["silo_commit"].get<std::string>().empty());
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".partial") << e.path();
}

TEST(Cli, VersionSaysWhichBuild) {
  // silo --version prints the version and the commit, exit 0 (it was "A subcommand is required", 106).
  const Result r = run_silo("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("silo ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("(commit "), std::string::npos) << r.output;
}

TEST(Cli, TextKeysWithQuotesAndBackslashesKeepTheRun) {
  // A name with a quote and a description with backslashes (a Windows path): the run completes, its
  // summary.json holds them exactly, silo analyze reads the /scene back, and --resume continues it.
  const std::string out = fresh_dir("cli-text-keys");
  const std::string sets = " --set 'description=C:\\runs\\a' --set 'name=a\"b' ";
  const Result r = run_silo("run " + tiny() + sets + "--set protocol.drain_time_s=0.05 --no-render --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = read_json(out + "/summary.json");
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["scene"]["name"], "a\"b");
  EXPECT_EQ(j["scene"]["description"], "C:\\runs\\a");
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".partial") << e.path();
  const Result a = run_silo("analyze " + out + "/run.h5 --json");
  ASSERT_EQ(a.code, 0) << a.output;
  const Result res = run_silo("run --resume " + out + "/run.h5 --set protocol.drain_time_s=0.1 --no-render --quiet");
  ASSERT_EQ(res.code, 0) << res.output;
  const nlohmann::json k = read_json(out + "/summary.json");
  EXPECT_EQ(k["scene"]["name"], "a\"b");
  EXPECT_EQ(k["scene"]["description"], "C:\\runs\\a");
}

TEST(Cli, BadCommandLinesSayWhatIsWantedAndExit2) {
  // A range check in words (CLI11's own said "not in range 0.000000 to 1797693…", exit 105), no
  // subcommand (exit 106), and a folder given as the scene (it settled the paper's 30,000 spheres).
  Result r = run_silo("bench --steps 0");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--steps: must be a number > 0"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("1797693"), std::string::npos) << r.output;
  r = run_silo("");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--help"), std::string::npos) << r.output;
  const std::string dir = fresh_dir("cli-folder-scene");
  fs::create_directories(dir);
  r = run_silo("run " + dir + " --no-render --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is a folder, not a scene file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/out/summary.json"));
}

TEST(Cli, ListKeysPrintsTheResolvedScene) {
  // --list-keys with a scene file and --set prints that scene's values after the overrides.
  const Result r = run_silo("run " + tiny() + " --set G=2 --list-keys");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("count = 300"), std::string::npos) << r.output;  // tiny's, not the default's 4000
  EXPECT_NE(r.output.find("g = 2.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("after 1 --set override"), std::string::npos) << r.output;
}

TEST(Cli, SecondRunReusesTheSettledPacking) {
  const std::string out = fresh_dir("cli-cache");
  ASSERT_EQ(run_silo("run " + tiny() + " --no-render --quiet --out " + out).code, 0);
  ASSERT_EQ(run_silo("run " + tiny() + " --no-render --quiet --out " + out + "2").code, 0);
  std::ifstream a(out + "/summary.json"), b(out + "2/summary.json");
  const auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  EXPECT_TRUE(jb["settle"]["from_cache"].get<bool>());
  // The drain from the cached packing is the drain from the fresh one, exit for exit.
  EXPECT_EQ(ja["particles_discharged"], jb["particles_discharged"]);
}

TEST(Cli, MissingSceneFile) {
  const Result r = run_silo("run /no/such/scene.toml --quiet --out " + fresh_dir("cli-missing"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/no/such/scene.toml: cannot open the scene file"), std::string::npos) << r.output;
}

TEST(Cli, MalformedToml) {
  const std::string bad = ::testing::TempDir() + "/malformed.toml";
  std::ofstream(bad) << "[silo\nwidth_m = 3\n";
  const std::string out = fresh_dir("cli-malformed");
  const Result r = run_silo("run " + bad + " --quiet --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("malformed TOML"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
}

TEST(Cli, UnknownKeyAndValueOutOfRange) {
  Result r = run_silo("run --set silo.outlet_width=3 --quiet --out " + fresh_dir("cli-unknown"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown key 'silo.outlet_width' (did you mean 'silo.outlet_width_m'?)"), std::string::npos) << r.output;
  r = run_silo("run --set E=1e7 --set dt=5e-4 --quiet --out " + fresh_dir("cli-dt"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("time.dt_s = 0.0005: must be > 0 and at most the stability limit"), std::string::npos) << r.output;
}

TEST(Cli, UnwritableOutputFolder) {
  const std::string file = ::testing::TempDir() + "/a-plain-file";
  std::ofstream(file) << "x";
  const Result r = run_silo("run " + tiny() + " --quiet --out " + file + "/sub");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("cannot create the output folder"), std::string::npos) << r.output;
}

TEST(Cli, BenchReportsThroughputAndPhases) {
  const Result r = run_silo("bench " + tiny() + " --steps 200 --warmup 50 --json --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_GT(j["particle_steps_per_s"].get<double>(), 0.0);
  for (const char* phase : {"neighbours", "contacts", "walls", "integration"}) EXPECT_TRUE(j["phases_s"].contains(phase)) << phase;
  EXPECT_TRUE(j["sampling"].contains("fraction_of_step_time"));
}

}  // namespace

// The hopper scene runs end to end as the README says (issue 12), smaller: its spheres settle in the
// wedge, leave through the outlet, and none is reported outside the walls.
TEST(Cli, TheHopperSceneRunsAndDrains) {
  const std::string out = fresh_dir("cli-hopper");
  const Result r = run_silo("run " + std::string(SILO_SOURCE_DIR) + "/assets/scenes/hopper.toml --set particles.count=800 --set silo.height_m=80 "
                            "--set protocol.drain_time_s=1.5 --no-render --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["scene"]["silo.hopper_half_angle_deg"], 30.0);
  EXPECT_GT(j["particles_discharged"].get<int>(), 20);
  EXPECT_LT(j["max_overlap_ratio"].get<double>(), 0.3);
}

// Softer than the paper's high-G, low-E corner (issue 13; that corner now settles with the default
// drag, docs/sweep.md): at G = 20, E = 2e3 the default drag of 2 /s lets the settle's collapse press a
// grain through the plug (t = 0.45 s); the settle is tried again with 2.2 sqrt(g G / d) = 30.8 /s,
// carries, and the run says so and records the drag it used.
TEST(Cli, AHighGammaSettleIsCarriedByMoreDragAndSaysSo) {
  const std::string out = fresh_dir("cli-settle-retry");
  const Result r = run_silo("run --set G=20 --set E=2e3 --set particles.count=1500 --set protocol.drain_time_s=0.1 --no-render --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("settling again with a drag of 30.8 /s"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_NEAR(j["settle"]["damping_per_s"].get<double>(), 2.2 * std::sqrt(20 * 9.8), 1e-9);
  EXPECT_EQ(j["scene"]["protocol.settle_damping_per_s"], 2.0);  // the scene is what it was
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_EQ(j["warnings"][0].get<std::string>().rfind("settled with a drag of 30.8 /s", 0), 0u) << j["warnings"];
}
