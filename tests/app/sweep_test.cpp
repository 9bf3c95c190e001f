// silo sweep: the grid a sweep file spans (values, log and linear ranges, the last axis fastest), shards
// that split it disjointly, bad files named, and on the tiny scene a sweep whose table is its runs'
// summaries, which resumes without running anything again, and whose shards give the serial table.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>

#include <sys/wait.h>

#include "app/sweep/sweep_spec.h"
#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;
using silo::app::read_sweep;
using silo::app::shard_points;
using silo::app::sweep_points;

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

TEST(Sweep, TheGridOfTheAxes) {
  const std::string dir = fresh_dir("sweep-spec");
  const std::string f = write_file(dir, "s.toml", R"(
[sweep]
name = "t"
replicas = 3
[[axis]]
key = "G"
values = [1, 2]
[[axis]]
key = "E"
log_range = [1e4, 1e6, 3]
[[axis]]
key = "D"
range = [6, 10, 3]
)");
  const auto spec = read_sweep(f);
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.replicas, 3);
  ASSERT_EQ(spec.axes.size(), 3u);
  EXPECT_NEAR(spec.axes[1].values[1], 1e5, 1e-6);  // evenly in log
  // The paper sweep's E axis: exactly the decades (unrounded, 1e4 * 1000^(1/3) = 99999.99999999999, a
  // scene with its own packing that a label "E=100000" does not tell apart).
  const std::string g = write_file(dir, "decades.toml", "[sweep]\n[[axis]]\nkey = \"E\"\nlog_range = [1e4, 1e7, 4]\n");
  EXPECT_EQ(read_sweep(g).axes[0].values, (std::vector<double>{1e4, 1e5, 1e6, 1e7}));
  EXPECT_NEAR(spec.axes[2].values[1], 8.0, 1e-12);  // evenly
  const auto pts = sweep_points(spec);
  ASSERT_EQ(pts.size(), 18u);
  EXPECT_EQ(pts[0].label, "G=1_E=10000_D=6");
  EXPECT_EQ(pts[1].label, "G=1_E=10000_D=8");  // the last axis varies fastest
  EXPECT_EQ(pts[17].label, "G=2_E=1e+06_D=10");
  // Shards are disjoint and together hold every point once.
  std::multiset<int> seen;
  for (int i = 1; i <= 4; ++i)
    for (const auto& p : shard_points(pts, i, 4)) seen.insert(p.index);
  EXPECT_EQ(seen.size(), 18u);
  for (int k = 0; k < 18; ++k) EXPECT_EQ(seen.count(k), 1u) << k;
  EXPECT_THROW(shard_points(pts, 5, 4), std::runtime_error);
  // --only D=8: 6 of the 18 points. In grid order they all have an odd index, so shards by index would
  // give both to one of two shards; taken selection first, each shard gets 3, and all 18 stay covered.
  const std::vector<std::string> only = {"D=8"};
  const auto ordered = silo::app::selection_first(spec, pts, only);
  ASSERT_EQ(ordered.size(), 18u);
  std::multiset<int> again;
  for (int i = 1; i <= 2; ++i) {
    int chosen = 0;
    for (const auto& p : shard_points(ordered, i, 2)) {
      again.insert(p.index);
      chosen += silo::app::point_selected(spec, p, only);
    }
    EXPECT_EQ(chosen, 3) << "shard " << i;
  }
  for (int k = 0; k < 18; ++k) EXPECT_EQ(again.count(k), 1u) << k;
  EXPECT_TRUE(silo::app::point_selected(spec, pts[1], {"E=1e4", "D=8,10"}));
  EXPECT_FALSE(silo::app::point_selected(spec, pts[1], {"E=1e5"}));
  EXPECT_THROW(silo::app::point_selected(spec, pts[1], {"E=2e4"}), std::runtime_error);
  EXPECT_THROW(silo::app::point_selected(spec, pts[1], {"E"}), std::runtime_error);
}

TEST(Sweep, BadFilesAreNamed) {
  const std::string dir = fresh_dir("sweep-bad");
  auto message = [](const std::string& f) {
    try {
      read_sweep(f);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string no_axis = write_file(dir, "a.toml", "[sweep]\nname = \"x\"\n");
  EXPECT_NE(message(no_axis).find("no [[axis]]"), std::string::npos) << message(no_axis);
  const std::string bad_point = write_file(dir, "b.toml", "[sweep]\n[[axis]]\nkey = \"E\"\nvalues = [1e5, -1]\n");
  const std::string m = message(bad_point);
  EXPECT_NE(m.find("E=-1"), std::string::npos) << m;  // the point that is not a valid scene
  EXPECT_NE(m.find(bad_point), std::string::npos) << m;
}

nlohmann::json rows_by_label(const nlohmann::json& table) {
  nlohmann::json m = nlohmann::json::object();
  for (const auto& r : table["rows"]) m[r["label"].get<std::string>() + "/" + std::to_string(r["replica"].get<int>())] = r;
  return m;
}

TEST(SweepCli, TableResumeAndShards) {
  const std::string dir = fresh_dir("sweep-cli");
  const std::string f = write_file(dir, "tiny_sweep.toml", "[sweep]\nname = \"tiny\"\nscene = \"" + tiny() +
                                                               "\"\nreplicas = 2\ndrain_time_s = 2.0\n[[axis]]\nkey = \"G\"\nvalues = [1, 2]\n");
  const std::string out = dir + "/out";
  const Result r = run_silo("sweep " + f + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("run 4/4"), std::string::npos) << r.output;
  const nlohmann::json t = read_json(out + "/sweep.json");
  EXPECT_EQ(t["status"], "completed");
  ASSERT_EQ(t["rows"].size(), 4u);
  ASSERT_EQ(t["points"].size(), 2u);
  for (const auto& row : t["rows"]) {
    EXPECT_EQ(row["status"], "completed");
    const nlohmann::json s = read_json(out + "/" + row["dir"].get<std::string>() + "/summary.json");
    EXPECT_EQ(row["discharge_rate_per_s"], s["discharge"]["rate_per_s"]);
    EXPECT_EQ(row["state_hash"], s["state_hash"]);
    EXPECT_EQ(s["scene"]["gravity.g"].get<double>(), row["axes"]["G"].get<double>());
    EXPECT_EQ(s["scene"]["protocol.seed"].get<double>(), row["seed"].get<double>());
  }
  // Stronger gravity drains faster (mean over the replicas).
  EXPECT_GT(t["points"][1]["means"]["discharge_rate_per_s"]["mean"].get<double>(),
            t["points"][0]["means"]["discharge_rate_per_s"]["mean"].get<double>());
  // The figures and the report beside the table (app/sweep/sweep_figures.h): the phase space and the
  // discharge against G can always be drawn; the report names each claim.
  EXPECT_TRUE(fs::exists(out + "/figures/phase_space.png"));
  EXPECT_TRUE(fs::exists(out + "/figures/discharge_vs_G.png"));
  {
    std::ifstream md(out + "/sweep.md");
    std::stringstream text;
    text << md.rdbuf();
    EXPECT_NE(text.str().find("| discharge W ∝ √G (Beverloo) |"), std::string::npos) << text.str();
  }
  std::ifstream c(out + "/sweep.csv");
  std::string header;
  std::getline(c, header);
  EXPECT_EQ(header.rfind("point,label,replica,seed,status,axes,discharge_rate_per_s", 0), 0u) << header;
  // Run again: every run is finished, none runs again, the table is the same.
  const Result again = run_silo("sweep " + f + " --out " + out);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("(0 run now"), std::string::npos) << again.output;
  EXPECT_EQ(read_json(out + "/sweep.json")["rows"], t["rows"]);
  // Two shards into another folder: together, the serial table's state hashes and numbers.
  const std::string sh = dir + "/shards";
  ASSERT_EQ(run_silo("sweep " + f + " --out " + sh + " --shard 1/2").code, 0);
  ASSERT_EQ(run_silo("sweep " + f + " --out " + sh + " --shard 2/2").code, 0);
  const nlohmann::json a = read_json(sh + "/sweep.shard-1-of-2.json"), b = read_json(sh + "/sweep.shard-2-of-2.json");
  EXPECT_EQ(a["rows"].size() + b["rows"].size(), 4u);
  const nlohmann::json serial = rows_by_label(t);
  for (const nlohmann::json* part : {&a, &b})
    for (const auto& row : (*part)["rows"]) {
      const auto& s = serial[row["label"].get<std::string>() + "/" + std::to_string(row["replica"].get<int>())];
      EXPECT_EQ(row["state_hash"], s["state_hash"]);
      EXPECT_EQ(row["discharge_rate_per_s"], s["discharge_rate_per_s"]);
    }
  EXPECT_FALSE(fs::exists(sh + "/sweep.md"));  // a shard's share has no figures; --merge draws them
  EXPECT_NE(run_silo("sweep " + f + " --shard 3/2").code, 0);
  // Inside a SLURM array (task 1 of 0–1, as bench/slurm/sweep.sbatch runs it) the shard is 2/2.
  {
    const std::string slurm = dir + "/slurm";
    const std::string cmd = cache_env() + "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=2 " +
                            std::string(SILO_BINARY) + " sweep " + f + " --quiet --out " + slurm + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    ASSERT_TRUE(fs::exists(slurm + "/sweep.shard-2-of-2.json"));
    const nlohmann::json rows = read_json(slurm + "/sweep.shard-2-of-2.json")["rows"];
    ASSERT_EQ(rows.size(), b["rows"].size());
    for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k]["state_hash"], b["rows"][k]["state_hash"]) << k;
  }
  // --merge assembles the shards: the serial table's rows, in grid order, and the same per-point means.
  const std::string merged = dir + "/merged";
  const Result m = run_silo("sweep --merge " + sh + " --out " + merged);
  ASSERT_EQ(m.code, 0) << m.output;
  const nlohmann::json mt = read_json(merged + "/sweep.json");
  EXPECT_TRUE(fs::exists(merged + "/sweep.md"));
  EXPECT_EQ(mt["status"], "completed");
  ASSERT_EQ(mt["rows"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    for (const char* col : {"label", "replica", "seed", "state_hash", "discharge_rate_per_s", "wave_speed_m_per_s"})
      EXPECT_EQ(mt["rows"][k][col], t["rows"][k][col]) << k << " " << col;
  }
  nlohmann::json merged_means = mt["points"][1]["means"], serial_means = t["points"][1]["means"];
  merged_means.erase("wall_time_s");  // the only column that differs between two runs of the same point
  serial_means.erase("wall_time_s");
  EXPECT_EQ(merged_means, serial_means);
  // A finished copy of a run wins over one that is not, whatever the order of the folder's tables: a
  // sweep.json left from before the shards finished (its rows missing) does not hide them, and a
  // stale shard table (a run failed there, since finished) does not hide a finished sweep.json.
  {
    nlohmann::json stale = mt;
    for (auto& row : stale["rows"]) row["status"] = "missing", row["dir"] = fs::relative(row["dir"].get<std::string>(), sh).string();
    std::ofstream(sh + "/sweep.json") << stale.dump(2);
    const Result again = run_silo("sweep --merge " + sh + " --out " + dir + "/merged-again");
    ASSERT_EQ(again.code, 0) << again.output;
    const nlohmann::json merged_again = read_json(dir + "/merged-again/sweep.json");
    for (const auto& row : merged_again["rows"]) EXPECT_EQ(row["status"], "completed");
    std::ofstream(sh + "/sweep.json") << merged_again.dump(2);
    nlohmann::json failed = read_json(sh + "/sweep.shard-2-of-2.json");
    for (auto& row : failed["rows"]) row["status"] = "failed";
    std::ofstream(sh + "/sweep.shard-2-of-2.json") << failed.dump(2);
    const Result third = run_silo("sweep --merge " + sh + " --out " + dir + "/merged-third");
    ASSERT_EQ(third.code, 0) << third.output;
    const nlohmann::json merged_third = read_json(dir + "/merged-third/sweep.json");
    for (const auto& row : merged_third["rows"]) EXPECT_EQ(row["status"], "completed");
  }
  // A shard alone is an incomplete sweep, and says so (exit 3).
  const Result half = run_silo("sweep --merge " + dir + "/half --out " + dir + "/half");
  EXPECT_NE(half.code, 0);
  fs::create_directories(dir + "/half");
  fs::copy_file(sh + "/sweep.shard-1-of-2.json", dir + "/half/sweep.shard-1-of-2.json");
  const Result one = run_silo("sweep --merge " + dir + "/half --out " + dir + "/half-out");
  EXPECT_EQ(one.code, 3) << one.output;
  EXPECT_EQ(read_json(dir + "/half-out/sweep.json")["status"], "incomplete");
}

// --only and --replicas run a sub-grid now and leave the rest for later: the table keeps every run
// finished before (status "partial" until the whole grid is), and the last call runs only what is left.
TEST(SweepCli, OnlyAndReplicasRunASubGridAndKeepWhatIsFinished) {
  const std::string dir = fresh_dir("sweep-only");
  const std::string f = write_file(dir, "tiny_sweep.toml", "[sweep]\nname = \"tiny\"\nscene = \"" + tiny() +
                                                               "\"\nreplicas = 2\ndrain_time_s = 1.0\n[[axis]]\nkey = \"G\"\nvalues = [1, 2]\n");
  const std::string out = dir + "/out";
  const Result first = run_silo("sweep " + f + " --out " + out + " --only G=2 --replicas 1");
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("run 1/1 G=2 replica 0"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("3 left for later"), std::string::npos) << first.output;
  nlohmann::json t = read_json(out + "/sweep.json");
  EXPECT_EQ(t["status"], "partial");
  ASSERT_EQ(t["rows"].size(), 1u);
  EXPECT_EQ(t["rows"][0]["label"], "G=2");
  EXPECT_EQ(t["rows"][0]["replica"], 0);
  ASSERT_EQ(t["points"].size(), 1u);
  // The other point, both replicas: the G=2 run is kept in the table, not run again.
  const Result second = run_silo("sweep " + f + " --out " + out + " --only G=1");
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("(2 run now"), std::string::npos) << second.output;
  t = read_json(out + "/sweep.json");
  EXPECT_EQ(t["status"], "partial");
  EXPECT_EQ(t["rows"].size(), 3u);
  // Everything: only the one run left runs, and the sweep is complete.
  const Result last = run_silo("sweep " + f + " --out " + out);
  ASSERT_EQ(last.code, 0) << last.output;
  EXPECT_NE(last.output.find("(1 run now"), std::string::npos) << last.output;
  t = read_json(out + "/sweep.json");
  EXPECT_EQ(t["status"], "completed");
  EXPECT_EQ(t["rows"].size(), 4u);
  // A filter on an axis the sweep does not have, or a value off its axis, is refused with what it has.
  const Result no_axis = run_silo("sweep " + f + " --out " + out + " --only D=6");
  EXPECT_EQ(no_axis.code, 2) << no_axis.output;
  EXPECT_NE(no_axis.output.find("AXIS one of the sweep's axes (G)"), std::string::npos) << no_axis.output;
  const Result off_axis = run_silo("sweep " + f + " --out " + out + " --only G=3");
  EXPECT_EQ(off_axis.code, 2) << off_axis.output;
  EXPECT_NE(off_axis.output.find("'3' is not a value of axis G (1, 2)"), std::string::npos) << off_axis.output;
}

// A sweep stopped by Ctrl-C writes a table that still lists every run finished before, also those of
// points after the one it stopped in (it used to end there, and a merge then lost them).
TEST(SweepCli, AnInterruptedSweepKeepsEveryFinishedRunInItsTable) {
  const std::string dir = fresh_dir("sweep-interrupted");
  const std::string f = write_file(dir, "tiny_sweep.toml", "[sweep]\nname = \"tiny\"\nscene = \"" + tiny() +
                                                               "\"\nreplicas = 1\ndrain_time_s = 20.0\n[[axis]]\nkey = \"G\"\nvalues = [1, 2]\n");
  const std::string out = dir + "/out";
  // G = 2 first, alone; then the whole sweep, stopped while G = 1 runs (60 s of drain: tens of seconds of wall).
  ASSERT_EQ(run_silo("sweep " + f + " --out " + out + " --only G=2").code, 0);
  // SIGINT once the G = 1 run has begun (its folder exists), not at a fixed time: a fast machine
  // finished it, a slow one was still reading the sweep file.
  const std::string run_dir = out + "/points/G=1/replica_0";
  const std::string cmd = "bash -c '" + cache_env() + std::string(SILO_BINARY) + " sweep " + f + " --quiet --out " + out +
                          " > /dev/null 2>&1 & pid=$!; for i in $(seq 600); do [ -d " + run_dir +
                          " ] && break; sleep 0.05; done; sleep 0.3; kill -INT $pid; wait $pid'";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc)) << rc;
  EXPECT_EQ(WEXITSTATUS(rc), 130);
  const nlohmann::json t = read_json(out + "/sweep.json");
  EXPECT_EQ(t["status"], "interrupted");
  const nlohmann::json rows = rows_by_label(t);
  ASSERT_TRUE(rows.contains("G=2/0")) << t["rows"];  // after the point it stopped in, finished before
  EXPECT_EQ(rows["G=2/0"]["status"], "completed");
  if (rows.contains("G=1/0")) {
    EXPECT_NE(rows["G=1/0"]["status"], "completed");  // the run it stopped
  }
}

TEST(SweepCli, JobsRunShardsAtOnceAndMergeToTheSerialTable) {
  // --jobs 2: two shard processes of one thread each, then merged: the serial table bit for bit, and the
  // figures; refused together with --shard.
  const std::string dir = fresh_dir("sweep-jobs");
  const std::string f = write_file(dir, "tiny_sweep.toml", "[sweep]\nname = \"tiny\"\nscene = \"" + tiny() +
                                                               "\"\nreplicas = 2\ndrain_time_s = 2.0\n[[axis]]\nkey = \"G\"\nvalues = [1, 2]\n");
  ASSERT_EQ(run_silo("sweep " + f + " --quiet --out " + dir + "/serial").code, 0);
  const Result r = run_silo("sweep " + f + " --out " + dir + "/jobs --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 jobs of 1 thread each"), std::string::npos) << r.output;
  const nlohmann::json serial = read_json(dir + "/serial/sweep.json"), jobs = read_json(dir + "/jobs/sweep.json");
  EXPECT_EQ(jobs["status"], "completed");
  ASSERT_EQ(jobs["rows"].size(), serial["rows"].size());
  for (std::size_t k = 0; k < serial["rows"].size(); ++k)
    for (const char* col : {"label", "replica", "seed", "state_hash", "discharge_rate_per_s", "wave_speed_m_per_s"})
      EXPECT_EQ(jobs["rows"][k][col], serial["rows"][k][col]) << k << " " << col;
  EXPECT_TRUE(fs::exists(dir + "/jobs/sweep.md"));
  const Result bad = run_silo("sweep " + f + " --out " + dir + "/bad --jobs 2 --shard 1/2");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("--jobs runs shards of its own"), std::string::npos) << bad.output;
}

#ifdef SILO_MPIRUN
TEST(SweepCli, MpirunRanksAreShardsAndRankZeroMerges) {
  // mpirun -np 2 silo sweep: rank r runs the share r + 1 of 2 (silo reads the rank from Open MPI's
  // environment), rank 0 waits for rank 1's table, merges and draws; the table equals the serial one
  // bit for bit (state hashes and numbers).
  const std::string dir = fresh_dir("sweep-mpi");
  const std::string f = write_file(dir, "tiny_sweep.toml", "[sweep]\nname = \"tiny\"\nscene = \"" + tiny() +
                                                               "\"\nreplicas = 2\ndrain_time_s = 2.0\n[[axis]]\nkey = \"G\"\nvalues = [1, 2]\n");
  ASSERT_EQ(run_silo("sweep " + f + " --quiet --out " + dir + "/serial").code, 0);
  const Result r = run_silo_raw(cache_env() + std::string(SILO_MPIRUN) + " --allow-run-as-root --oversubscribe -np 2 " +
                                std::string(SILO_BINARY) + " sweep " + f + " --out " + dir + "/mpi");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("sweep.shard-1-of-2.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sweep.shard-2-of-2.json"), std::string::npos) << r.output;
  const nlohmann::json serial = read_json(dir + "/serial/sweep.json"), mpi = read_json(dir + "/mpi/sweep.json");
  EXPECT_EQ(mpi["status"], "completed");
  ASSERT_EQ(mpi["rows"].size(), serial["rows"].size());
  for (std::size_t k = 0; k < serial["rows"].size(); ++k)
    for (const char* col : {"label", "replica", "seed", "state_hash", "discharge_rate_per_s", "wave_speed_m_per_s", "bulk_volume_fraction"})
      EXPECT_EQ(mpi["rows"][k][col], serial["rows"][k][col]) << k << " " << col;
  EXPECT_TRUE(fs::exists(dir + "/mpi/sweep.md"));
  EXPECT_TRUE(fs::exists(dir + "/mpi/figures/phase_space.png"));
}
#endif

}  // namespace
