// silo sweep SWEEP.toml [--out DIR] [--shard I/N]: every point of a sweep file's grid, each replica a
// silo run of its own in DIR/points/LABEL/replica_K/, and the table of their headline numbers in
// DIR/sweep.json and DIR/sweep.csv (DIR/sweep.shard-I-of-N.* for a shard). A finished run (its
// summary.json says "completed") is never run again, so a killed sweep resumes where it stopped; runs
// of different points share settled packings through the cache (app/packing_cache.h). Inside a SLURM
// job array the shard comes from SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT.
#include <nlohmann/json.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>
#include <stdexcept>
#include <string>
#include <thread>

#include "app/commands.h"
#include "app/progress.h"
#include "app/output_dir.h"
#include "app/pipeline/signals.h"
#include "app/scene_file.h"
#include "app/sweep/sweep_figures.h"
#include "app/sweep/sweep_spec.h"
#include "app/sweep/sweep_table.h"
#include "app/version.h"

namespace silo::app {

namespace {

namespace fs = std::filesystem;

// The rank and size of an MPI launch, read from the launcher's environment (Open MPI's
// OMPI_COMM_WORLD_*, MPICH/Hydra's PMI_*): {0, 1} outside one. silo does not link MPI: rank r runs
// the share r + 1 of N like --shard, and rank 0 then waits for the other ranks' tables in the shared
// output folder and merges them, so the same binary runs with or without mpirun.
std::pair<int, int> mpi_rank_size() {
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const char* r = std::getenv(rank);
    const char* n = std::getenv(size);
    if (r && n && std::atoi(n) >= 1 && std::atoi(r) >= 0 && std::atoi(r) < std::atoi(n)) return {std::atoi(r), std::atoi(n)};
  }
  return {0, 1};
}

// The shard from --shard I/N, else from a SLURM array task, else from an MPI launch, else 1/1.
std::pair<int, int> shard_of(const SweepOptions& o) {
  if (!o.shard.empty()) {
    int i = 0, n = 0;
    char extra = 0;
    if (std::sscanf(o.shard.c_str(), "%d/%d%c", &i, &n, &extra) != 2 || n < 1 || i < 1 || i > n)
      throw std::runtime_error("--shard " + o.shard + ": give I/N with 1 <= I <= N, e.g. --shard 2/4");
    return {i, n};
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id && count) {
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    const int n = std::atoi(count), i = std::atoi(id) - (min ? std::atoi(min) : 0) + 1;
    if (n >= 1 && i >= 1 && i <= n) return {i, n};
  }
  const auto [rank, size] = mpi_rank_size();
  if (size > 1) return {rank + 1, size};
  return {1, 1};
}

// The figures and sweep.md beside a whole sweep's table; a line per figure that could not be drawn.
void figures_and_report(const GlobalOptions& g, const nlohmann::json& table, const fs::path& out) {
  try {
    const SweepFigureFiles f = write_sweep_figures(table, out);
    if (g.quiet) return;
    std::fprintf(stderr, "sweep: %zu figures in %s, report %s\n", f.figures.size(), (out / "figures").string().c_str(), f.report.c_str());
    for (const std::string& s : f.skipped) std::fprintf(stderr, "sweep: figure not drawn: %s\n", s.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep: figures and report not written: %s\n", e.what());
  }
}

nlohmann::json read_summary(const fs::path& p);

// Rank 0 of an MPI launch: waits until every other rank's table in out is final (written since
// `since`, status no longer "running"), saying so once a minute. mpirun ends the job if a rank dies.
void wait_for_ranks(const GlobalOptions& g, const fs::path& out, int size, fs::file_time_type since) {
  const auto t0 = std::chrono::steady_clock::now();
  auto last_said = t0;
  for (;;) {
    int ready = 1;  // this rank's own
    for (int k = 2; k <= size; ++k) {
      const fs::path p = out / ("sweep.shard-" + std::to_string(k) + "-of-" + std::to_string(size) + ".json");
      std::error_code ec;
      if (!fs::exists(p, ec) || fs::last_write_time(p, ec) < since) continue;
      const nlohmann::json t = read_summary(p);
      if (t.is_object() && t.value("status", "running") != "running") ++ready;
    }
    if (ready == size) return;
    if (pipeline::stop_requested()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!g.quiet && now - last_said > std::chrono::seconds(60)) {
      std::fprintf(stderr, "sweep: rank 0 waits for %d of %d ranks' tables (%s)\n", size - ready, size,
                   format_duration(std::chrono::duration<double>(now - t0).count()).c_str());
      last_said = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

// --jobs J: J child processes of this binary, each `sweep FILE --out DIR --shard k/J --threads T`,
// waited for (SIGINT or SIGTERM here is passed on to them), then merged as --merge DIR. The shards'
// runs are the serial sweep's (the thread count changes no bit), so the table is the same.
int sweep_jobs(const GlobalOptions& g, const SweepOptions& o, const fs::path& out) {
  const int jobs = o.jobs;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / jobs);
  if (!g.quiet)
    std::fprintf(stderr, "sweep: %d jobs of %d thread%s each (%d cores) -> %s\n", jobs, threads, threads == 1 ? "" : "s", cores,
                 out.string().c_str());
  std::vector<pid_t> children;
  for (int k = 1; k <= jobs; ++k) {
    std::vector<std::string> args = {"silo", "sweep", o.file, "--out", out.string(), "--shard",
                                     std::to_string(k) + "/" + std::to_string(jobs), "--threads", std::to_string(threads)};
    for (const std::string& f : o.only) args.insert(args.end(), {"--only", f});
    if (o.replicas > 0) args.insert(args.end(), {"--replicas", std::to_string(o.replicas)});
    if (g.quiet) args.push_back("--quiet");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) {
      for (pid_t c : children) kill(c, SIGTERM);
      throw std::runtime_error("--jobs: could not start a sweep process (posix_spawn failed)");
    }
    children.push_back(pid);
  }
  pipeline::install_stop_handlers();
  int failed = 0, stopped = 0;
  bool passed_on = false;
  std::size_t running = children.size();
  while (running > 0) {
    if (pipeline::stop_requested() && !passed_on) {
      for (pid_t c : children)
        if (c > 0) kill(c, SIGTERM);
      passed_on = true;
    }
    for (pid_t& c : children) {
      if (c <= 0) continue;
      int status = 0;
      if (waitpid(c, &status, WNOHANG) != c) continue;
      c = 0;
      --running;
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (code == 130 || code == 143) ++stopped;
      else if (code != 0) ++failed;
    }
    if (running > 0) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  pipeline::uninstall_stop_handlers();
  if (stopped > 0 || pipeline::stop_requested()) return exit_code_for_stop(pipeline::stop_signal());
  SweepOptions m;
  m.merge = {out.string()};
  m.out = out.string();
  const int rc = sweep_merge_command(g, m);
  return failed > 0 ? 3 : rc;
}

nlohmann::json read_summary(const fs::path& p) {
  std::ifstream f(p);
  if (!f) return nullptr;
  try {
    return nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

}  // namespace

int sweep_command(const GlobalOptions& g, const SweepOptions& o) {
  const SweepSpec spec = read_sweep(o.file);  // every point checked before anything runs
  // (not a structured binding: the lambdas below capture these, which clang 14, the fuzz build, refuses)
  const std::pair<int, int> shard = shard_of(o);
  const int shard_i = shard.first, shard_n = shard.second;
  const std::vector<SweepPoint> all = sweep_points(spec);
  // With --only, the shards share the chosen points evenly: they come first in the order shards take.
  std::vector<SweepPoint> mine = shard_points(selection_first(spec, all, o.only), shard_i, shard_n);
  std::sort(mine.begin(), mine.end(), [](const SweepPoint& a, const SweepPoint& b) { return a.index < b.index; });
  const fs::path out = o.out.empty() ? fs::path("runs") / ("sweep-" + spec.name) : fs::path(o.out);
  fs::create_directories(out / "points");
  if (o.jobs > 1) {
    if (!o.shard.empty() || std::getenv("SLURM_ARRAY_TASK_ID") || mpi_rank_size().second > 1)
      throw std::runtime_error("--jobs runs shards of its own: not with --shard, a SLURM array task or mpirun");
    return sweep_jobs(g, o, out);
  }
  const auto [mpi_rank, mpi_size] = mpi_rank_size();
  const bool mpi_launch = o.shard.empty() && !std::getenv("SLURM_ARRAY_TASK_ID") && mpi_size > 1;
  // Shard tables older than this are an earlier sweep's (rank 0 waits for this launch's).
  const fs::file_time_type started = fs::file_time_type::clock::now() - std::chrono::seconds(2);
  const std::uint64_t seed0 = load_scene(spec.scene, spec.sets).sim.seed;
  const std::string stem = shard_n == 1 ? "sweep" : "sweep.shard-" + std::to_string(shard_i) + "-of-" + std::to_string(shard_n);
  auto say = [&](const std::string& line) {
    if (g.quiet) return;
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  };
  say("sweep " + spec.name + ": " + std::to_string(all.size()) + " points x " + std::to_string(spec.replicas) +
      " replicas" + (shard_n > 1 ? ", shard " + std::to_string(shard_i) + "/" + std::to_string(shard_n) + ": " +
                                       std::to_string(mine.size()) + " points"
                                 : "") +
      " -> " + out.string());

  std::vector<nlohmann::json> rows;
  nlohmann::json points = nlohmann::json::array();
  const int runs_total = static_cast<int>(mine.size()) * spec.replicas;
  int runs_done = 0, runs_fresh = 0, failed = 0;
  double fresh_wall = 0;
  bool interrupted = false;
  const auto wall0 = std::chrono::steady_clock::now();
  auto write_tables = [&](const std::string& status) {
    nlohmann::json j;
    j["sweep"] = {{"name", spec.name}, {"file", spec.source}, {"scene", spec.scene}, {"set", spec.sets},
                  {"replicas", spec.replicas}, {"drain_time_s", spec.drain_time_s}, {"points", all.size()}};
    j["shard"] = {{"index", shard_i}, {"count", shard_n}, {"points", mine.size()}};
    j["status"] = status;
    j["silo_version"] = silo_version();
    j["silo_commit"] = silo_commit();
    j["points"] = points;
    j["rows"] = rows;
    write_text_atomically((out / (stem + ".json")).string(), j.dump(2) + "\n");
    write_text_atomically((out / (stem + ".csv")).string(), sweep_csv(rows));
    return j;
  };

  // --only and --replicas choose what runs now; the table keeps every run of the share finished before.
  int runs_left = 0;  // runs of the share neither finished nor chosen now: they stay for a later call
  auto replica_dir = [&](const SweepPoint& p, int k) { return out / "points" / p.label / ("replica_" + std::to_string(k)); };
  auto finished = [&](const nlohmann::json& s) { return s.is_object() && s.value("status", "") == "completed"; };
  auto chosen_now = [&](const SweepPoint& p, int k) { return point_selected(spec, p, o.only) && (o.replicas <= 0 || k < o.replicas); };
  int runs_to_do = 0;  // chosen now and not finished: what the progress and the ETA count
  for (const SweepPoint& p : mine)
    for (int k = 0; k < spec.replicas; ++k)
      if (chosen_now(p, k) && !finished(read_summary(replica_dir(p, k) / "summary.json"))) ++runs_to_do;
  pipeline::install_stop_handlers();
  for (const SweepPoint& p : mine) {
    std::vector<nlohmann::json> point_rows;
    for (int k = 0; k < spec.replicas; ++k) {
      const fs::path dir = replica_dir(p, k);
      const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(k);
      nlohmann::json s = read_summary(dir / "summary.json");
      const bool done = finished(s);
      // Once stopped, nothing more runs; the table still lists every run finished before (an interrupted
      // shard's table used to end at the point it stopped in, dropping the later points' finished runs).
      if (!done && (interrupted || !chosen_now(p, k))) {
        ++runs_left;
        continue;
      }
      if (!done) {
        RunOptions r;
        r.scene = spec.scene;
        r.sets = spec.sets;
        for (const std::string& x : p.sets()) r.sets.push_back(x);
        r.sets.push_back("protocol.seed=" + std::to_string(seed));
        if (o.threads > 0) r.sets.push_back("run.threads=" + std::to_string(o.threads));
        if (spec.drain_time_s > 0) r.sets.push_back("protocol.drain_time_s=" + std::to_string(spec.drain_time_s));
        r.out = dir.string();
        r.no_render = !spec.render;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        const int left = runs_to_do - runs_fresh;
        say("sweep: run " + std::to_string(runs_fresh + 1) + "/" + std::to_string(runs_to_do) + " " + p.label + " replica " +
            std::to_string(k) + (runs_fresh > 0 ? ", ETA " + format_duration(fresh_wall / runs_fresh * left) : "") + " (" +
            format_duration(elapsed) + " so far)");
        GlobalOptions quiet = g;
        quiet.quiet = true;
        const auto t0 = std::chrono::steady_clock::now();
        int rc = 0;
        try {
          std::fflush(stdout);
          rc = run_command(quiet, r);
        } catch (const std::exception& e) {
          rc = 2;
          say("sweep: " + p.label + " replica " + std::to_string(k) + " failed: " + e.what());
        }
        pipeline::install_stop_handlers();  // the run restored the default actions at its end
        fresh_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++runs_fresh;
        if (rc == 130 || rc == 143 || pipeline::stop_requested()) interrupted = true;
        if (rc != 0 && !interrupted) ++failed;
        s = read_summary(dir / "summary.json");
      }
      ++runs_done;
      const nlohmann::json row = sweep_row(p, k, seed, fs::relative(dir, out).string(), s.is_object() ? s : nlohmann::json::object());
      point_rows.push_back(row);
      rows.push_back(row);
    }
    if (!point_rows.empty())
      points.push_back({{"point", p.index}, {"label", p.label}, {"axes", point_rows[0]["axes"]}, {"means", point_means(point_rows)}});
    if (!interrupted) write_tables("running");  // once stopped, the table is written once, whole, below
  }
  pipeline::uninstall_stop_handlers();
  const std::string status = interrupted ? "interrupted"
                             : failed    ? "completed with failures"
                             : runs_left ? "partial"
                                         : "completed";
  const nlohmann::json table = write_tables(status);
  // A shard's table is a share of the grid: its figures come with --merge.
  if (shard_n == 1) figures_and_report(g, table, out);
  if (!g.quiet)
    std::printf("silo sweep %s: %d of %d runs in this %s (%d run now, %d failed, %d left for later), %s -> %s/%s.json, .csv\n",
                spec.name.c_str(), runs_done, runs_total, shard_n > 1 ? "shard" : "sweep", runs_fresh, failed,
                runs_left, status.c_str(), out.string().c_str(), stem.c_str());
  if (interrupted) return exit_code_for_stop(pipeline::stop_signal());
  if (mpi_launch && mpi_rank == 0) {
    // Rank 0 merges the ranks' tables into sweep.json and draws the figures.
    wait_for_ranks(g, out, mpi_size, started);
    if (pipeline::stop_requested()) return exit_code_for_stop(pipeline::stop_signal());
    SweepOptions m;
    m.merge = {out.string()};
    m.out = out.string();
    const int rc = sweep_merge_command(g, m);
    return failed ? 3 : rc;
  }
  return failed ? 3 : 0;
}

int sweep_merge_command(const GlobalOptions& g, const SweepOptions& o) {
  // Every sweep.json and sweep.shard-I-of-N.json in the given folders: their rows, each (point, replica)
  // once, in grid order; the per-point means computed again; one sweep.json / sweep.csv in --out.
  std::vector<nlohmann::json> tables;
  auto status_rank = [](const nlohmann::json& row) {
    const std::string st = row.value("status", "missing");
    return st == "completed" ? 3 : st == "missing" ? 0 : st == "failed" ? 1 : 2;
  };
  for (std::size_t folder = 0; folder < o.merge.size(); ++folder) {
    const std::string& d = o.merge[folder];
    if (!fs::is_directory(d)) throw std::runtime_error("--merge " + d + ": not a folder");
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      if (n == "sweep.json" || (n.rfind("sweep.shard-", 0) == 0 && e.path().extension() == ".json")) {
        nlohmann::json t = read_summary(e.path());
        if (!t.is_object() || !t.contains("rows")) throw std::runtime_error(e.path().string() + ": not a sweep table");
        t["_from"] = e.path().string();
        t["_folder"] = folder;
        tables.push_back(std::move(t));
      }
    }
  }
  if (tables.empty()) throw std::runtime_error("--merge: no sweep.json or sweep.shard-*.json in the given folders");
  // In each folder (in the order given) its merged sweep.json first, then its shards by name: the
  // directory's own order is arbitrary.
  std::stable_sort(tables.begin(), tables.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    const fs::path pa = a["_from"].get<std::string>(), pb = b["_from"].get<std::string>();
    const auto key = [](const nlohmann::json& t, const fs::path& p) {
      return std::make_tuple(t["_folder"].get<std::size_t>(), p.filename() != "sweep.json", p.filename().string());
    };
    return key(a, pa) < key(b, pb);
  });
  const nlohmann::json& first = tables.front()["sweep"];
  std::map<std::pair<int, int>, nlohmann::json> rows;  // (point, replica) -> row
  std::vector<std::string> from;
  for (const nlohmann::json& t : tables) {
    if (t["sweep"]["name"] != first["name"] || t["sweep"]["points"] != first["points"] || t["sweep"]["replicas"] != first["replicas"])
      throw std::runtime_error(t["_from"].get<std::string>() + ": another sweep (" + t["sweep"]["name"].dump() + ", " +
                               t["sweep"]["points"].dump() + " points) than " + tables.front()["_from"].get<std::string>());
    from.push_back(t["_from"].get<std::string>());
    const fs::path base = fs::path(t["_from"].get<std::string>()).parent_path();
    for (nlohmann::json row : t["rows"]) {
      row["dir"] = (base / row["dir"].get<std::string>()).lexically_normal().string();
      const std::pair<int, int> key{row["point"].get<int>(), row["replica"].get<int>()};
      // A finished copy of a run wins over one that is not (a folder's sweep.json from before a shard
      // finished the run again lists it as missing or failed); among equals the later table.
      auto it = rows.find(key);
      if (it == rows.end() || status_rank(row) >= status_rank(it->second)) rows[key] = std::move(row);
    }
  }
  std::vector<nlohmann::json> ordered;
  nlohmann::json points = nlohmann::json::array();
  std::vector<nlohmann::json> group;
  auto close_point = [&]() {
    if (group.empty()) return;
    points.push_back({{"point", group[0]["point"]}, {"label", group[0]["label"]}, {"axes", group[0]["axes"]},
                      {"means", point_means(group)}});
    group.clear();
  };
  for (const auto& [key, row] : rows) {
    if (!group.empty() && group[0]["point"].get<int>() != key.first) close_point();
    group.push_back(row);
    ordered.push_back(row);
  }
  close_point();
  const std::size_t expected = first["points"].get<std::size_t>() * first["replicas"].get<std::size_t>();
  std::size_t completed = 0;
  for (const auto& r : ordered) completed += r["status"] == "completed" ? 1 : 0;
  const fs::path out = o.out.empty() ? fs::path(o.merge.front()) : fs::path(o.out);
  fs::create_directories(out);
  nlohmann::json j;
  j["sweep"] = first;
  j["shard"] = {{"index", 1}, {"count", 1}, {"merged_from", from}};
  j["status"] = completed == expected ? "completed" : "incomplete";
  j["silo_version"] = silo_version();
  j["silo_commit"] = silo_commit();
  j["points"] = points;
  j["rows"] = ordered;
  write_text_atomically((out / "sweep.json").string(), j.dump(2) + "\n");
  write_text_atomically((out / "sweep.csv").string(), sweep_csv(ordered));
  figures_and_report(g, j, out);
  if (!g.quiet)
    std::printf("silo sweep --merge: %zu tables, %zu of %zu runs (%zu completed) -> %s/sweep.json, .csv\n", tables.size(),
                ordered.size(), expected, completed, out.string().c_str());
  return completed == expected ? 0 : 3;
}

}  // namespace silo::app
