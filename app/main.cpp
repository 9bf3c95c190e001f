// silo: the command line. Subcommands run, bench, accuracy, analyze, render, gui (docs/DESIGN.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/store/library.h"
#include "app/commands.h"
#include "app/data_dir.h"
#include "app/replicas.h"
#include "app/scene_file.h"
#include "app/scene_keys.h"
#include "app/version.h"

using namespace silo::app;

namespace {
// Range checks that say what they want in words (CLI11's own print "not in range 0.000000 to
// 1797693134862315708145274237317043567980…").
CLI::Validator number_above(double lo, bool inclusive) {
  return CLI::Validator(
      [lo, inclusive](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && (inclusive ? v >= lo : v > lo)) return "";
        } catch (const std::exception&) {
        }
        return "must be a number " + std::string(inclusive ? ">= " : "> ") + (lo == 0 ? "0" : std::to_string(lo)) + ", got \"" + text + "\"";
      },
      inclusive ? "NUMBER >= 0" : "NUMBER > 0");
}
const CLI::Validator kPositive = number_above(0, false);
const CLI::Validator kNonNegative = number_above(0, true);
const char* kSceneHelp = "scene file (TOML), or the name of an installed one (paper.toml in PREFIX/share/silo/scenes); none = the built-in default";
}  // namespace

int main(int argc, char** argv) {
  silo::store::skip_library_shutdown_at_exit();  // before any HDF5 call (app/store/library.h)
  // llvmpipe draws with every core by default; the simulation needs them more. One rasteriser thread
  // (unless the user chose otherwise) keeps movie-mode rendering from slowing the simulation.
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  CLI::App cli{"silo: an in-situ visualization laboratory for granular silo flow (DEM)"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", silo_version_line(), "print the version and the commit it was built from, and exit");
  GlobalOptions g;
  cli.add_flag("-q,--quiet", g.quiet, "no progress output");
  cli.add_flag("--no-cache", g.no_cache, "settle afresh; do not read or write the settled-packing cache");

  RunOptions run;
  bool list_keys = false;
  auto* run_cmd = cli.add_subcommand("run", "run a scene end to end: settle, open the outlet, drain, measure, draw");
  run_cmd->add_option("scene", run.scene, kSceneHelp);
  run_cmd->add_option("--set", run.sets, "override a scene key: --set key=value (e.g. E=1e6, G=2, D=10)");
  run_cmd->add_option("--out", run.out, "output folder (summary.json, run.h5, frames/, movie.mp4)")->capture_default_str();
  run_cmd->add_flag("--no-render", run.no_render, "no PNG frames, movie or VTK files (silo render writes them later)");
  run_cmd->add_option("--resume", run.resume, "continue from the checkpoint in RUN.h5");
  run_cmd->add_option("--replicas", run.replicas,
                      "run N replicas (protocol.seed = seed + k) into OUT/replica_K/ and report mean, spread and chi2 of the"
                      " headline numbers in OUT/replicas.json")
      ->check(kPositive);
  run_cmd->add_flag("--render-replicas", run.render_replicas, "with --replicas: frames and movie for every replica (default: replica 0 only)");
  run_cmd->add_flag("--list-keys", list_keys, "print every scene key with its value in SCENE (or the built-in default) after the --set overrides, and exit");
  run_cmd->add_flag("-q,--quiet", g.quiet, "no progress output");

  BenchOptions bench;
  auto* bench_cmd = cli.add_subcommand("bench", "engine throughput of the flow phase, particle-steps/s, per phase");
  bench_cmd->add_option("scene", bench.scene, kSceneHelp);
  bench_cmd->add_option("--set", bench.sets, "override a scene key: --set key=value");
  bench_cmd->add_option("--steps", bench.steps, "timed steps")->capture_default_str()->check(kPositive);
  bench_cmd->add_option("--warmup", bench.warmup, "untimed steps of flow first")->capture_default_str()->check(kNonNegative);
  bench_cmd->add_option("--threads", bench.threads, "threads (0 = all cores)")->check(kNonNegative);
  bench_cmd->add_flag("--json", bench.json, "print JSON");
  bench_cmd->add_option("--export-lammps", bench.export_lammps, "write the settled packing as a LAMMPS data file");
  bench_cmd->add_flag("-q,--quiet", g.quiet, "no progress output");

  AccuracyOptions acc;
  auto* acc_cmd = cli.add_subcommand("accuracy", "speed against error of the fidelity rungs (2d, mixed, contact dt) on one scene");
  acc_cmd->add_option("scene", acc.scene, kSceneHelp);
  acc_cmd->add_option("--set", acc.sets, "override a scene key for the reference and every rung: --set key=value");
  acc_cmd->add_option("--rungs", acc.rungs,
                      "comma-separated rungs (reference,replica,contact_dt,2d,mixed,contact_dt+mixed,all); none = all");
  acc_cmd->add_option("--drain", acc.drain_s, "simulated seconds of drain per rung (default: the scene's protocol.drain_time_s)")
      ->check(kPositive);
  acc_cmd->add_option("--out", acc.out, "output folder for accuracy.json and accuracy.png (default: runs/accuracy-<scene name>)");
  acc_cmd->add_flag("--json", acc.json, "print the JSON instead of the table");
  acc_cmd->add_flag("-q,--quiet", g.quiet, "no progress output");

  std::string file, out_dir = "runs/render";
  AnalyzeOptions an;
  auto* analyze_cmd = cli.add_subcommand("analyze", "recompute waves and discharge from a stored run (HDF5)");
  analyze_cmd->add_option("file", an.file, "RUN.h5 (any HDF5 file with /spacetime/vy, /spacetime/time, /spacetime/height)")->required();
  analyze_cmd->add_flag("--json", an.json, "print JSON");
  analyze_cmd->add_option("--gravity-g,--G", an.gravity_g,
                          "gravity in g = 9.8 m/s^2 of a file without /scene (e.g. a LAMMPS recording); default: the built-in scene's")
      ->check(kPositive);
  analyze_cmd->add_option("--youngs-modulus-pa,--E", an.youngs_modulus_pa, "Young's modulus, Pa, of a file without /scene")
      ->check(kPositive);
  analyze_cmd->add_option("--diameter-m", an.diameter_m, "particle diameter, m, of a file without /scene")->check(kPositive);
  analyze_cmd->add_option("--outlet-width-m,--D", an.outlet_width_m, "outlet width, m, of a file without /scene (derived numbers only)")
      ->check(kPositive);

  auto* render_cmd = cli.add_subcommand("render", "draw the frames of a stored run again, without simulating");
  render_cmd->add_option("file", file, "RUN.h5")->required();
  render_cmd->add_option("--out", out_dir, "output folder")->capture_default_str();
  std::vector<std::string> render_sets;
  render_cmd->add_option("--set", render_sets, "change how it is drawn: output.* and render.* keys (e.g. output.frame_width_px=640)");

  SweepOptions sweep;
  auto* sweep_cmd = cli.add_subcommand("sweep", "run every point of a sweep file (axes of scene keys, replicas) and tabulate them");
  sweep_cmd->add_option("file", sweep.file, "SWEEP.toml (assets/sweeps/quick.toml, paper.toml; a bare name is also looked up in PREFIX/share/silo/sweeps)");
  sweep_cmd->add_option("--out", sweep.out, "output folder (default runs/sweep-NAME): points/LABEL/replica_K/, sweep.json, sweep.csv");
  sweep_cmd->add_option("--shard", sweep.shard, "run the share I of N (1 <= I <= N) of the points; default: all, or the SLURM array task");
  sweep_cmd->add_option("--merge", sweep.merge, "assemble the tables (sweep.json, sweep.shard-I-of-N.json) in these folders into --out (default the first)");
  sweep_cmd->add_option("--jobs", sweep.jobs, "run J shards at once on this machine (processes), then merge them (default 1)")
      ->check(kPositive);
  sweep_cmd->add_option("--threads", sweep.threads, "simulation threads per run (default: the scene's; cores / J with --jobs J)")
      ->check(kNonNegative);
  sweep_cmd->add_option("--only", sweep.only, "run only the points whose AXIS is one of the values (AXIS=V[,V...], repeatable); the table keeps every finished run")
      ->type_name("AXIS=V,...");
  sweep_cmd->add_option("--replicas", sweep.replicas, "run only the first R replicas of each point now (default: the file's count)")
      ->check(kPositive);
  sweep_cmd->add_flag("-q,--quiet", g.quiet, "no progress output");

  RunOptions show;
  auto* scene_cmd = cli.add_subcommand("scene", "scene files: show what a scene file and --set resolve to");
  scene_cmd->require_subcommand(1);
  auto* show_cmd = scene_cmd->add_subcommand("show", "print the resolved scene as a scene file, each value with a comment saying where it came from");
  show_cmd->add_option("scene", show.scene, kSceneHelp);
  show_cmd->add_option("--set", show.sets, "override a scene key: --set key=value");

  std::string gui_scene;
  std::vector<std::string> gui_sets;
  auto* gui_cmd = cli.add_subcommand("gui", "explore a scene live in a window (needs a display)");
  gui_cmd->add_option("scene", gui_scene, kSceneHelp);
  gui_cmd->add_option("--set", gui_sets, "override a scene key: --set key=value");
  std::string gui_script;
  gui_cmd->add_option("--script", gui_script, "scripted interaction, e.g. \"click:Open outlet;until:1.0;export:f.png;quit\"");

  // Every help page ends with the exit codes (README, "Exit codes").
  const std::string exit_codes =
      "Exit codes: 0 done; 1 cannot run here (silo gui without a display); 2 bad input (command line, scene file or\n"
      "value, unreadable file: the message says which); 3 the simulation stopped with an error; 130 stopped by\n"
      "Ctrl-C (SIGINT); 143 stopped by SIGTERM.";
  cli.footer(exit_codes);
  for (CLI::App* sub : cli.get_subcommands({})) {
    sub->footer(exit_codes);
    for (CLI::App* subsub : sub->get_subcommands({})) subsub->footer(exit_codes);
  }

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad command line: exit 2 like any other bad input, with CLI11's message and where to look.
    std::fprintf(stderr, "silo: error: %s\n(silo --help, or silo SUBCOMMAND --help, lists the options)\n", e.what());
    return 2;
  }
  // A bare name that is not a file here is looked up among the installed scenes and sweeps
  // (PREFIX/share/silo/{scenes,sweeps}, app/data_dir.h): `silo run paper.toml` from any folder.
  run.scene = find_data_file(run.scene, "scenes");
  bench.scene = find_data_file(bench.scene, "scenes");
  acc.scene = find_data_file(acc.scene, "scenes");
  gui_scene = find_data_file(gui_scene, "scenes");
  show.scene = find_data_file(show.scene, "scenes");
  sweep.file = find_data_file(sweep.file, "sweeps");
  try {
    if (run_cmd->parsed()) {
      if (list_keys) {
        // The resolved scene: the file's values (or the built-in default's) with the --set overrides.
        const std::string from = run.scene.empty() ? std::string("the built-in default scene") : run.scene;
        const Scene scene = load_scene(run.scene, run.sets);
        const std::string base = scene_base_text(scene);
        std::cout << "# every scene key, with its value in " << from
                  << (run.sets.empty() ? std::string() : " after " + std::to_string(run.sets.size()) + " --set override(s)") << "\n"
                  << (base.empty() ? std::string() : "# inherits " + base + "\n") << scene_to_toml(scene) << std::endl;
        return 0;
      }
      if (run.replicas >= 2) return replicas_command(g, run);
      return run_command(g, run);
    }
    if (show_cmd->parsed()) {
      const Scene scene = load_scene(show.scene, show.sets);
      const std::string base = scene_base_text(scene);
      std::cout << "# The scene " << (show.scene.empty() ? std::string("the built-in default") : show.scene) << " resolves to"
                << (show.sets.empty() ? std::string() : " after " + std::to_string(show.sets.size()) + " --set override(s)")
                << (base.empty() ? std::string() : "; it inherits " + base) << ".\n"
                << "# Each value's comment says where it came from; this text reads back as the same scene.\n"
                << scene_to_toml_with_origins(scene) << std::flush;
      return 0;
    }
    if (bench_cmd->parsed()) return bench_command(g, bench);
    if (sweep_cmd->parsed()) {
      if (!sweep.merge.empty()) return sweep_merge_command(g, sweep);
      if (sweep.file.empty()) throw std::runtime_error("silo sweep: give SWEEP.toml, or --merge DIR... to assemble shards");
      return sweep_command(g, sweep);
    }
    if (acc_cmd->parsed()) return accuracy_command(g, acc);
    if (analyze_cmd->parsed()) return analyze_command(g, an);
    if (render_cmd->parsed()) return render_command(g, file, out_dir, render_sets);
    if (gui_cmd->parsed()) return gui_command(g, gui_scene, gui_sets, gui_script);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "silo: error: %s\n", e.what());
    return 2;
  }
  return 1;
}
