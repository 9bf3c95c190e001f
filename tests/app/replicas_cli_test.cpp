// silo run --replicas on the tiny scene: N replica folders, each a run of its own with seed + k, and
// OUT/replicas.json with the mean, spread and each replica's value, consistent with the replica summaries.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>
#include <thread>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;

TEST(ReplicasCli, ThreeReplicasAndTheirAggregate) {
  const std::string out = fresh_dir("cli-replicas");
  const Result r = run_silo("run " + tiny() + " --replicas 3 --set protocol.drain_time_s=2 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("replica 3/3 (seed 3)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("overall ETA"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("discharge rate"), std::string::npos) << r.output;
  std::vector<nlohmann::json> s;
  std::set<std::string> hashes;
  for (int k = 0; k < 3; ++k) {
    const std::string d = out + "/replica_" + std::to_string(k);
    ASSERT_TRUE(fs::exists(d + "/summary.json")) << d;
    EXPECT_TRUE(fs::exists(d + "/run.h5")) << d;
    s.push_back(read_json(d + "/summary.json"));
    EXPECT_EQ(s[k]["status"], "completed");
    EXPECT_EQ(s[k]["scene"]["protocol.seed"].get<double>(), 1.0 + k);  // tiny's seed is the default, 1
    hashes.insert(s[k]["state_hash"].get<std::string>());
  }
  EXPECT_EQ(hashes.size(), 3u) << "the seeds must give different runs";
  // Frames and movie for replica 0 only.
  EXPECT_TRUE(fs::exists(out + "/replica_0/frames"));
  EXPECT_FALSE(fs::exists(out + "/replica_1/frames"));
  EXPECT_FALSE(fs::exists(out + "/replica_2/movie.mp4"));

  ASSERT_TRUE(fs::exists(out + "/replicas.json"));
  const nlohmann::json a = read_json(out + "/replicas.json");
  EXPECT_EQ(a["status"], "completed");
  EXPECT_EQ(a["replicas_completed"], 3);
  EXPECT_EQ(a["runs"].size(), 3u);
  EXPECT_FALSE(a["statistic"].get<std::string>().empty());
  const auto& q = a["quantities"];
  for (const char* name : {"discharge_rate_per_s", "flow_wave_speed_m_per_s", "flow_wave_frequency_hz",
                           "flow_wave_wavelength_m", "static_front_speed_m_per_s", "bulk_volume_fraction"})
    ASSERT_TRUE(q.contains(name)) << name;

  // Every replica's value is its summary's; mean and spread are those of the values.
  auto check = [&](const std::string& name, auto value_of, auto err_of) {
    const auto& e = q[name];
    ASSERT_EQ(e["values"].size(), 3u) << name;
    double sum = 0, n = 0;
    std::vector<double> xs;
    for (int k = 0; k < 3; ++k) {
      const nlohmann::json v = value_of(s[k]);
      const auto& got = e["values"][k];
      EXPECT_EQ(got["seed"], 1 + k);
      if (v.is_null()) {
        EXPECT_TRUE(got["value"].is_null()) << name << " " << k;
        EXPECT_TRUE(got.contains("unresolved_reason"));
        continue;
      }
      EXPECT_DOUBLE_EQ(got["value"].get<double>(), v.get<double>()) << name << " " << k;
      const nlohmann::json err = err_of(s[k]);
      if (!err.is_null()) {
        EXPECT_DOUBLE_EQ(got["err"].get<double>(), err.get<double>()) << name;
      }
      xs.push_back(v.get<double>());
      sum += v.get<double>();
      ++n;
    }
    EXPECT_EQ(e["n_resolved"].get<int>(), static_cast<int>(n)) << name;
    if (n == 0) return;
    EXPECT_NEAR(e["mean"].get<double>(), sum / n, 1e-12 * std::fabs(sum / n)) << name;
    if (n < 2) return;
    double ss = 0;
    for (double x : xs) ss += (x - sum / n) * (x - sum / n);
    const double spread = std::sqrt(ss / (n - 1));
    EXPECT_NEAR(e["spread"].get<double>(), spread, 1e-9 * spread + 1e-15) << name;
    EXPECT_NEAR(e["sem"].get<double>(), spread / std::sqrt(n), 1e-9 * spread + 1e-15) << name;
    EXPECT_FALSE(e["verdict"].get<std::string>().empty());
  };
  check("discharge_rate_per_s", [](const nlohmann::json& j) { return j["discharge"]["rate_per_s"]; },
        [](const nlohmann::json& j) { return j["discharge"]["rate_err_per_s"]; });
  check("flow_wave_speed_m_per_s", [](const nlohmann::json& j) { return j["waves"]["speed_m_per_s"]; },
        [](const nlohmann::json& j) { return j["waves"]["speed_err_m_per_s"]; });
  check("flow_wave_frequency_hz", [](const nlohmann::json& j) { return j["waves"]["frequency_hz"]; },
        [](const nlohmann::json& j) { return j["waves"]["frequency_err_hz"]; });
  check("static_front_speed_m_per_s", [](const nlohmann::json& j) { return j["waves_static"]["speed_m_per_s"]; },
        [](const nlohmann::json& j) { return j["waves_static"]["speed_err_m_per_s"]; });
  check("bulk_volume_fraction", [](const nlohmann::json& j) { return j["bulk_volume_fraction"]; },
        [](const nlohmann::json&) { return nlohmann::json(nullptr); });
  // Over 2 s of drain the tiny scene's rate is resolved in every replica and has a χ² verdict.
  const auto& d = q["discharge_rate_per_s"];
  ASSERT_EQ(d["n_resolved"], 3) << d.dump(2);
  ASSERT_TRUE(d["chi2"].is_number()) << d.dump(2);
  EXPECT_EQ(d["dof"], 2);
  EXPECT_EQ(d["errors_cover_scatter"].get<bool>(), d["p_value"].get<double>() >= 0.05);
  EXPECT_TRUE(q["bulk_volume_fraction"]["chi2"].is_null());  // φ carries no single-run error

  // silo analyze OUT analyses every replica's run.h5 again: with the same analysis, the same values and
  // statistics, in OUT/replicas_reanalyzed.json, and the runs' own files untouched.
  const auto before = fs::last_write_time(out + "/replica_1/summary.json");
  const Result ra = run_silo("analyze " + out);
  ASSERT_EQ(ra.code, 0) << ra.output;
  EXPECT_NE(ra.output.find("3 replicas analysed again"), std::string::npos) << ra.output;
  ASSERT_TRUE(fs::exists(out + "/replicas_reanalyzed.json"));
  const nlohmann::json b = read_json(out + "/replicas_reanalyzed.json");
  EXPECT_EQ(b["replicas_reanalyzed"], 3);
  for (const char* name : {"discharge_rate_per_s", "flow_wave_speed_m_per_s", "flow_wave_frequency_hz",
                           "static_front_speed_m_per_s", "bulk_volume_fraction"}) {
    const auto& x = q[name];
    const auto& y = b["quantities"][name];
    EXPECT_EQ(y["n_resolved"], x["n_resolved"]) << name;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(y["values"][k]["value"], x["values"][k]["value"]) << name << " " << k;
  }
  EXPECT_EQ(fs::last_write_time(out + "/replica_1/summary.json"), before);
  // A folder that is not a replica set is refused, saying what it wants.
  const Result bad = run_silo("analyze " + out + "/replica_0");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("replicas.json"), std::string::npos) << bad.output;
}

// Ctrl-C during a replica stops it cleanly (its own summary says so), starts no other, and
// replicas.json says the set was interrupted and what completed.
TEST(ReplicasCli, InterruptStopsTheSetCleanly) {
  const std::string out = fresh_dir("cli-replicas-sigint");
  const pid_t pid = spawn_silo({"run", tiny(), "--replicas", "3", "--no-render", "--out", out, "--set", "drain=60"});
  ASSERT_GE(pid, 0);
  const std::string partial = out + "/replica_0/run.h5.partial";
  for (int k = 0; k < 600 && !fs::exists(partial); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(read_json(out + "/replica_0/summary.json")["status"], "interrupted");
  EXPECT_FALSE(fs::exists(out + "/replica_1"));
  const nlohmann::json a = read_json(out + "/replicas.json");
  EXPECT_EQ(a["status"], "interrupted");
  EXPECT_EQ(a["replicas_completed"], 0);
  ASSERT_EQ(a["runs"].size(), 1u);
  EXPECT_EQ(a["runs"][0]["status"], "interrupted");
  EXPECT_EQ(a["quantities"]["discharge_rate_per_s"]["n_resolved"], 0);
}

TEST(ReplicasCli, RefusesResume) {
  const Result r = run_silo("run --replicas 2 --resume nowhere.h5 --out " + fresh_dir("cli-replicas-resume"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--replicas cannot be combined with --resume"), std::string::npos) << r.output;
}

}  // namespace
