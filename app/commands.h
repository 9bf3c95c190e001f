// The silo subcommands. Each returns the process exit code; main.cpp parses the options.
#pragma once
#include <limits>
#include <string>
#include <vector>

namespace silo::app {

struct GlobalOptions {
  bool quiet = false;             // --quiet: no progress lines
  bool no_cache = false;          // --no-cache: settle afresh, do not read or write the packing cache
};

struct RunOptions {
  std::string scene;                   // empty = built-in default
  std::vector<std::string> sets;       // --set key=value
  std::string out = "runs/latest";     // --out DIR
  bool no_render = false;              // --no-render
  std::string resume;                  // --resume RUN.h5
  int replicas = 1;                    // --replicas N (N >= 2: app/replicas.h)
  bool render_replicas = false;        // --render-replicas: frames and movie for every replica, not only replica 0
};

struct BenchOptions {
  std::string scene;
  std::vector<std::string> sets;
  int steps = 2000;                    // --steps
  int warmup = 500;                    // --warmup (steps of flow before timing)
  int threads = 0;                     // --threads (0 = the scene's)
  bool json = false;                   // --json
  std::string export_lammps;           // --export-lammps FILE
};

struct AccuracyOptions {
  std::string scene;                   // empty = built-in default
  std::vector<std::string> sets;       // --set key=value (applied to the reference and every rung)
  std::string rungs;                   // --rungs a,b,c (empty = all; the reference always runs)
  double drain_s = -1;                 // --drain S (< 0 = the scene's protocol.drain_time_s)
  std::string out;                     // --out DIR (empty = runs/accuracy-<scene name>)
  bool json = false;                   // --json
};

struct AnalyzeOptions {
  std::string file;                    // RUN.h5 (or any HDF5 file with /spacetime)
  bool json = false;                   // --json
  // The scene values of a file without /scene (e.g. a LAMMPS recording); NaN = not given. Given for a
  // silo file, they win over its /scene.
  double gravity_g = std::numeric_limits<double>::quiet_NaN();          // --gravity-g (alias --G)
  double youngs_modulus_pa = std::numeric_limits<double>::quiet_NaN();  // --youngs-modulus-pa (alias --E)
  double diameter_m = std::numeric_limits<double>::quiet_NaN();         // --diameter-m
  double outlet_width_m = std::numeric_limits<double>::quiet_NaN();     // --outlet-width-m (alias --D)
};

struct SweepOptions {
  std::string file;                    // SWEEP.toml
  std::string out;                     // --out DIR (default runs/sweep-NAME)
  std::string shard;                   // --shard I/N ("" = all, or the SLURM array task)
  std::vector<std::string> merge;      // --merge DIR...: assemble the tables of shards run anywhere
  int jobs = 1;                        // --jobs J: J shards at once on this machine, then merged
  int threads = 0;                     // --threads N: simulation threads per run (0 = the scene's; cores / J with --jobs)
  std::vector<std::string> only;       // --only AXIS=V[,V...]: run only this sub-grid now (the rest stays to run later)
  int replicas = 0;                    // --replicas R: run only the first R replicas of each point now (0 = the file's)
};

int run_command(const GlobalOptions& g, const RunOptions& o);
// silo sweep (app/sweep/cmd_sweep.cpp).
int sweep_command(const GlobalOptions& g, const SweepOptions& o);
int sweep_merge_command(const GlobalOptions& g, const SweepOptions& o);
// The exit code of a run stopped by a signal: 143 for SIGTERM (128 + 15), 130 for SIGINT or a request.
int exit_code_for_stop(int signal);
int bench_command(const GlobalOptions& g, const BenchOptions& o);
int accuracy_command(const GlobalOptions& g, const AccuracyOptions& o);
int analyze_command(const GlobalOptions& g, const AnalyzeOptions& o);
// silo analyze DIR (the output folder of silo run --replicas): every replica's run.h5 analysed again and
// the replica statistics computed again, into DIR/replicas_reanalyzed.json.
int reanalyze_replicas_command(const GlobalOptions& g, const AnalyzeOptions& o);
int render_command(const GlobalOptions& g, const std::string& file, const std::string& out,
                   const std::vector<std::string>& sets = {});
int gui_command(const GlobalOptions& g, const std::string& scene, const std::vector<std::string>& sets,
                const std::string& script = "");

}  // namespace silo::app
