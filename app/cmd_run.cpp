// silo run: settle (or load the cached packing), open the outlet, drain, measuring in situ.
//
// Threads: this (simulation) thread advances the InSituRun (app/run/), which steps the engine,
// samples the spacetime column every sample interval and publishes a Frame at every frame time
// (and a data-only Frame every 0.05 s) to the ConsumerThread (app/run/consumer_thread.h), whose
// bounded blocking channel feeds the tracker, the store and the renderer.
#include <nlohmann/json.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "analysis/derived.h"
#include "analysis/discharge.h"
#include "analysis/json.h"
#include "analysis/packing.h"
#include "app/commands.h"
#include "app/memory_budget.h"
#include "app/output_dir.h"
#include "app/packing_cache.h"
#include "app/run_consumer.h"
#include "app/scene_file.h"
#include "app/scene_keys.h"
#include "app/render_output.h"
#include "app/run/consumer_thread.h"
#include "app/run/drain_schedule.h"
#include "app/run/in_situ_run.h"
#include "app/run/thread_tuner.h"
#include "app/sinks.h"
#include "app/store_output.h"
#include "app/store/analysis_bridge.h"
#include "app/store/store_cut_back.h"
#include "app/store/store_probe.h"
#include "app/store/store_reader.h"
#include "app/summary.h"
#include "app/vtk_output.h"
#include "pipeline/signals.h"

namespace silo::app {
namespace {

using Clock = std::chrono::steady_clock;

std::string fmt_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// When a run fails on a step taken from the contact rule, say so and how to take a smaller one.
std::string time_step_hint(const sim::SimConfig& c) {
  if (c.dt_rule != sim::TimeStepRule::Contact) return "";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                " (the time step %.3g s came from time.dt_rule = \"contact\" with time.dt_contact_fraction = %g; a smaller"
                " fraction, or --set time.dt_rule=fixed with time.dt_s, may carry this case)",
                c.dt_s, c.dt_contact_fraction);
  return buf;
}

// What --resume needs from the stored run, read before the file is reopened for writing.
struct ResumeState {
  Scene scene;
  sim::Checkpoint checkpoint;
  std::size_t columns = 0;             // spacetime columns stored up to the checkpoint (replayed from the store)
  std::vector<sim::ExitRecord> exits;
  std::vector<double> frame_times_s;  // the stored frames up to the checkpoint (the writer drops the rest)
  std::string store_path, dir;
};

}  // namespace

int exit_code_for_stop(int signal) { return signal == SIGTERM ? 143 : 130; }

namespace {

// A resumed run's movie: the part written before the stop is set aside (movie.before-resume.mp4) while
// the resumed part is written, then the two are joined (ffmpeg's concat demuxer, streams copied: the same
// encoder settings) into movie.mp4. Returns a warning, or "" when joined or when there was nothing to join.
const char* kMovieBefore = "movie.before-resume.mp4";

// dir/first then dir/second into dir/out (ffmpeg's concat demuxer, streams copied); true if written.
bool concat_movies(const std::filesystem::path& dir, const std::string& first, const std::string& second,
                   const std::string& out) {
  std::error_code ec;
  const auto list = dir / "movie.concat.txt";
  {
    std::ofstream f(list);
    f << "file '" << first << "'\nfile '" << second << "'\n";
  }
  const std::string cmd = "cd '" + dir.string() + "' && ffmpeg -loglevel error -y -f concat -safe 0 -i movie.concat.txt -c copy '" +
                          out + "' > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  std::filesystem::remove(list, ec);
  if (rc == 0 && std::filesystem::exists(dir / out)) return true;
  std::filesystem::remove(dir / out, ec);
  return false;
}

// The movie before the stop is movie.mp4 if that run ended, or movie.partial.mp4 if it was killed
// (ffmpeg finishes the file when its pipe closes), after the part set aside by an earlier resume if that
// one was killed too. It is cut to the frames stored up to the checkpoint, because the resumed run draws
// the later ones again (bench/soak.sh found a killed run's part dropped and the frames after its
// checkpoint twice).
void set_movie_aside(const std::filesystem::path& dir, std::size_t frames_kept) {
  std::error_code ec;
  const std::filesystem::path before = dir / kMovieBefore;
  std::string src = "movie.mp4";
  if (!std::filesystem::exists(dir / src)) src = "movie.partial.mp4";
  if (!std::filesystem::exists(dir / src)) return;
  if (std::filesystem::exists(before) && concat_movies(dir, kMovieBefore, src, "movie.chain.mp4")) {
    std::filesystem::remove(dir / src, ec);
    src = "movie.chain.mp4";
  }
  const std::string cut = "ffmpeg -loglevel error -y -i '" + (dir / src).string() + "' -frames:v " +
                          std::to_string(frames_kept) + " -c copy '" + (dir / "movie.cut.mp4").string() + "' > /dev/null 2>&1";
  if (frames_kept == 0) {
    std::filesystem::remove(dir / src, ec);  // nothing was stored before the checkpoint
    std::filesystem::remove(before, ec);
  } else if (std::system(cut.c_str()) == 0 && std::filesystem::exists(dir / "movie.cut.mp4")) {
    std::filesystem::remove(dir / src, ec);
    std::filesystem::rename(dir / "movie.cut.mp4", before, ec);
  } else {
    std::filesystem::rename(dir / src, before, ec);  // uncut: better a repeated stretch than a lost one
  }
}

std::string join_movies(const std::filesystem::path& dir) {
  std::error_code ec;
  const auto before = dir / kMovieBefore, after = dir / "movie.mp4";
  if (!std::filesystem::exists(before)) return "";
  if (!std::filesystem::exists(after)) {  // no movie this time (--no-render): keep the earlier one as it was
    std::filesystem::rename(before, after, ec);
    return "";
  }
  const auto joined = dir / "movie.joined.mp4";
  if (!concat_movies(dir, kMovieBefore, "movie.mp4", "movie.joined.mp4"))
    return std::string("movie.mp4 holds the resumed part only (joining it to ") + kMovieBefore + " failed)";
  std::filesystem::rename(joined, after, ec);
  if (ec) return "cannot rename movie.joined.mp4 to movie.mp4: " + ec.message();
  std::filesystem::remove(before, ec);
  return "";
}

}  // namespace

namespace {

ResumeState read_resume(const RunOptions& o) {
  ResumeState r;
  r.store_path = o.resume;
  r.dir = std::filesystem::path(o.resume).parent_path().string();
  if (r.dir.empty()) r.dir = ".";
  // What a resume cannot honour is refused, not ignored: the scene is the run's own (/scene), the
  // outputs go to the run's folder, and only the drain time and the output keys may change (anything
  // else would continue a checkpoint under other physics while summary.json and /scene disagree).
  if (!o.scene.empty())
    throw std::runtime_error("--resume takes the scene from " + o.resume + "'s /scene; drop the scene file " + o.scene);
  if (o.out != RunOptions{}.out) {
    std::error_code ec;
    if (!std::filesystem::equivalent(o.out, r.dir, ec))
      throw std::runtime_error("--resume writes into the run's own folder " + r.dir + "; drop --out " + o.out +
                               " (or copy the folder first and resume the copy)");
  }
  for (const auto& set : o.sets) {
    const std::string key = resolve_alias(set.substr(0, set.find('=')));
    if (key != "protocol.drain_time_s" && key.rfind("output.", 0) != 0 && key.rfind("render.", 0) != 0)
      throw std::runtime_error("--resume cannot change " + key + " (" + set +
                               "): the checkpoint was made under the run's own scene; only protocol.drain_time_s and "
                               "the output.* and render.* keys can be set; start a new run for other values");
  }
  store::refuse_if_reading_crashes(o.resume);  // damaged metadata can crash HDF5 (app/store/store_probe.h)
  // The file is rewritten to hold exactly its checkpoint's state, whatever a kill left after it
  // (app/store/store_cut_back.h); the store sink then appends to it in place.
  const store::CutBackReport cut = store::cut_back_to_checkpoint(o.resume);
  for (const std::string& note : cut.notes) std::fprintf(stderr, "silo run --resume: %s\n", note.c_str());
  store::StoreReader reader(o.resume);
  if (!reader.has_checkpoint()) throw std::runtime_error(o.resume + ": no /checkpoint to resume from");
  r.scene = scene_from_store(reader, o.resume);
  for (const auto& set : o.sets) apply_override(r.scene, set);
  validate_scene(r.scene);
  r.checkpoint = reader.read_checkpoint();
  for (std::size_t k = 0; k < r.checkpoint.exit_tag.size(); ++k)
    r.exits.push_back({r.checkpoint.exit_tag[k], r.checkpoint.exit_time_s[k]});
  // (kept in a named vector: a pointer into the temporary one dangled, found by make test-asan)
  const std::vector<store::Attribute> checkpoint_attributes = reader.read_checkpoint_attributes();
  // The file now holds exactly the columns its checkpoint counts (cut back above).
  if (const auto* counted = store::find_attribute(checkpoint_attributes, "spacetime_columns");
      counted && std::holds_alternative<std::int64_t>(*counted) && reader.has_spacetime())
    r.columns = static_cast<std::size_t>(std::max<std::int64_t>(0, std::get<std::int64_t>(*counted)));
  const auto* frames_at_checkpoint = store::find_attribute(checkpoint_attributes, "frames");
  const std::int64_t kept = frames_at_checkpoint && std::holds_alternative<std::int64_t>(*frames_at_checkpoint)
                                ? std::get<std::int64_t>(*frames_at_checkpoint)
                                : 0;
  for (const auto& info : reader.list_frames())
    if (info.index < kept) r.frame_times_s.push_back(info.time_s);
  return r;
}

}  // namespace

namespace {

// A settle that fails names the likely cure: a smaller step, or more drag at large Γ (soft grains under
// strong gravity, where the settle's collapse can press grains beyond the contact model's range: G = 20,
// E = 1e4 on the default scene, the same particle at the same time with half the step; 50 /s carried it).
[[noreturn]] void rethrow_settle_error(const sim::SimError& err, const Scene& scene) {
  const std::string what = err.what();
  const bool overlap = collapse_failure(what);
  throw sim::SimError("while settling: " + what + time_step_hint(scene.sim) +
                      (overlap ? "; or more drag while settling, e.g. --set protocol.settle_damping_per_s=50 (now " +
                                     fmt_number(scene.sim.settle_damping_per_s) + " /s)"
                               : ""));
}

// Interrupted while settling: nothing drained and nothing cached, a summary that says so; the exit code.
int summary_of_interrupted_settle(const GlobalOptions& g, const SettleInterrupted& stop, OutputDir& out, RunRecord& rec,
                                  Progress& progress, Clock::time_point wall0) {
  progress.finish();
  pipeline::uninstall_stop_handlers();
  rec.interrupted = rec.interrupted_while_settling = true;
  rec.interrupt_signal = pipeline::stop_signal();
  rec.steps = stop.settle_steps;
  rec.simulated_s = 0;
  rec.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  rec.outputs = out.committed_names();
  write_summary(out, rec);
  out.commit_all();
  if (!g.quiet)
    std::fprintf(stderr, "silo run: interrupted while settling (%.3g s of settle, %lld steps); nothing was drained "
                         "or cached -> %s/summary.json\n",
                 stop.settle_time_s, static_cast<long long>(stop.settle_steps), out.path().c_str());
  return exit_code_for_stop(rec.interrupt_signal);
}

// The settled packing: beyond Hertz's validity is a warning of its own (the engine's once-only warning
// fired while settling, before anyone listened: the paper's high-G, low-E corners run, and say so), and
// its φ, Z and contacts go into the record.
void record_settled_packing(sim::Engine& e, const Scene& scene, RunRecord& rec, Progress& progress) {
  if (const double r = e.max_overlap_ratio(); r > sim::Engine::kHertzValidity) {
    char w[320];
    std::snprintf(w, sizeof w, "settled packing: max overlap delta/R = %.3g exceeds %.1f, where Hertz contact is outside its validity; results are qualitative%s",
                  r, sim::Engine::kHertzValidity,
                  r >= 1.0 ? " (delta/R >= 1: centres closer than one radius, the spheres interpenetrate)" : "");
    progress.message(std::string("warning: ") + w);
    rec.warnings.push_back(w);
  }
  e.on_warning = [&rec, &progress](const std::string& w) {
    progress.message("warning: " + w);
    rec.warnings.push_back(w);
  };
  rec.packing_settled = analysis::measure_packing(e.snapshot(), scene.sim);
}

// The PNG frames' first number: a resumed run's continue from the frames stored up to its checkpoint
// (they used to start at 0 again and overwrite them); PNGs numbered past that were drawn after the
// checkpoint by a run that was then killed, and are drawn again (bench/soak.sh found them twice). A
// fresh run removes the PNGs of an earlier run in the same folder.
int first_png_frame(const std::optional<ResumeState>& resume, OutputDir& out, Progress& progress) {
  if (!resume) {
    if (const int stale = out.remove_earlier_frames(); stale > 0)
      progress.message("removed " + std::to_string(stale) + " PNG frames of an earlier run from " + out.path() + "/frames");
    return 0;
  }
  const int first_frame = static_cast<int>(resume->frame_times_s.size());
  const std::filesystem::path frames_dir = std::filesystem::path(out.path()) / "frames";
  std::error_code ec;
  for (const auto& f : std::filesystem::directory_iterator(frames_dir, ec)) {
    const std::string n = f.path().filename().string();
    if (n.rfind("frame_", 0) == 0 && f.path().extension() == ".png" && std::atoi(n.c_str() + 6) >= first_frame)
      std::filesystem::remove(f.path(), ec);
  }
  return first_frame;
}

// A resumed run's stored columns and exits feed the tracker and the panel again (not the store), read
// from the store a batch at a time: a resume holds one batch of the record, not all of it (the 1e6-step
// soak's resumed segments held it for their whole run, 427 MB at the end; docs/hardening.md). The store
// sink opens the file for writing only at the first frame, after this.
void replay_stored_record(RunConsumer& consumer, const ResumeState& resume) {
  constexpr std::size_t kReplayBatch = 2048;
  const store::StoreReader stored(resume.store_path);
  for (std::size_t first = 0; first == 0 || first < resume.columns; first += kReplayBatch) {
    Frame before;
    if (resume.columns > 0) {
      const analysis::SpacetimeField batch =
          store::to_field(stored.read_spacetime_rows(first, std::min(kReplayBatch, resume.columns - first)));
      for (std::size_t k = 0; k < batch.n_times(); ++k) before.columns.push_back(batch.column(k));
    }
    if (first == 0) before.exits = resume.exits;
    consumer.replay(before);
  }
}

// What the drain measured and what the outputs cost, into the record the summary is written from.
void record_drain(RunRecord& rec, const Scene& scene, const sim::Engine& e, const InSituRun& run, RunConsumer& consumer,
                  const ThreadTuner& tuner, RenderOutput* renderer, const ViewerSinks& viewers) {
  rec.steps = e.step_count();
  rec.simulated_s = e.time_s();
  rec.particle_steps = run.particle_steps();
  if (!run.packings().empty()) rec.packing_flow = run.packings().front();
  rec.discharged = static_cast<std::int64_t>(e.exits().size());
  rec.particles_left = static_cast<std::int64_t>(e.particle_count());
  rec.max_overlap_ratio = e.max_overlap_seen();
  rec.sample_interval_s = run.schedule().sample_every * scene.sim.dt_s;
  rec.frames_drawn = consumer.frames_drawn();
  rec.waves = consumer.finish();
  rec.state_hash = e.state_hash();
  rec.sim_threads = scene.sim.threads > 0 ? scene.sim.threads : tuner.threads();
  rec.threads_choice = scene.sim.threads > 0 ? "" : tuner.report();
  if (renderer) {
    const auto t = renderer->timings();
    rec.render_draw_median_s = t.draw_ms / 1e3;
    rec.render_encode_median_s = t.png_ms / 1e3;
    rec.render_movie_median_s = t.mp4_ms / 1e3;
    for (const auto& [name, ms] : t.phases.named()) rec.render_phases_median_s.emplace_back(name, ms / 1e3);
    rec.render_encoder_cpu_per_frame_s = t.encoder_cpu_ms / 1e3;
    if (!renderer->error().empty()) rec.warnings.push_back("render: " + renderer->error());
  }
  if (viewers.vtk) rec.vtk_frame_write_median_s = viewers.vtk->frame_write_median_s();
}

}  // namespace

// silo run: settle (or resume), then the in-situ run with its consumers (store, tracker, frames,
// movie, viewers) until the drain ends, and the summary.

int run_command(const GlobalOptions& g, const RunOptions& o) {
  std::optional<ResumeState> resume;
  if (!o.resume.empty()) resume = read_resume(o);
  const Scene scene = resume ? resume->scene : load_scene(o.scene, o.sets);
  // Refused before anything large is allocated (the trackers' rings grow with the height bins).
  check_run_memory(scene, !o.no_render && (scene.output.png || scene.output.movie));
  OutputDir out(resume ? resume->dir : o.out);  // throws with the folder named if it cannot be written
  Progress progress(g.quiet);
  const auto wall0 = Clock::now();

  RunRecord rec;
  rec.scene = &scene;
  Prepared prep;
  // Ctrl-C (or SIGTERM) from here on stops the run cleanly, the settle included.
  pipeline::install_stop_handlers();
  if (resume) {
    prep.engine = std::make_unique<sim::Engine>(scene.sim, resume->checkpoint);
    rec.resumed_from_step = resume->checkpoint.step;
  } else {
    try {
      prep = prepare_settled(scene.sim, progress, !g.no_cache);
    } catch (const sim::SimError& err) {
      pipeline::uninstall_stop_handlers();
      rethrow_settle_error(err, scene);
    } catch (const SettleInterrupted& stop) {
      return summary_of_interrupted_settle(g, stop, out, rec, progress, wall0);
    }
  }
  sim::Engine& e = *prep.engine;
  rec.settle = prep.settle;
  rec.settled_from_cache = prep.from_cache;
  rec.settle_damping_per_s = prep.settle_damping_per_s > 0 ? prep.settle_damping_per_s : scene.sim.settle_damping_per_s;
  if (prep.settle_damping_per_s > 0) rec.warnings.push_back(prep.warnings.front());
  record_settled_packing(e, scene, rec, progress);

  // The run and its consumers: the store, then the frames, the movie and the viewers' files.
  RunSchedule schedule = drain_schedule(scene, resume.has_value());
  schedule.stop = pipeline::stop_requested;
  InSituRun run(scene, std::move(prep.engine), std::move(schedule));
  RunConsumer consumer(scene, run.heights_m());
  if (resume)
    consumer.add_sink(std::make_unique<StoreOutput>(scene, resume->store_path, run.heights_m()));
  else
    consumer.add_sink(std::make_unique<StoreOutput>(scene, out, run.heights_m()));
  const int first_frame = first_png_frame(resume, out, progress);
  if (resume && !o.no_render) set_movie_aside(out.path(), resume->frame_times_s.size());
  RenderOutput* renderer = add_render_sink(consumer, scene, out, o.no_render, progress, first_frame);
  const ViewerSinks viewers = add_viewer_sinks(consumer, scene, out, o.no_render, resume ? &resume->frame_times_s : nullptr);
  if (resume) replay_stored_record(consumer, *resume);

  ConsumerThread consumer_thread(consumer);
  run.add_feed([&](Frame f) { consumer_thread.push(std::move(f)); });

  // Between chunks: the thread count while it is being measured (run.threads = 0: all cores against one
  // less, thread_tuner.h), and the progress line.
  std::int64_t last_progress_step = 0;
  auto last_progress = Clock::now();
  ThreadTuner tuner(scene.sim.threads > 0 ? 1 : omp_get_max_threads(), run.schedule().end_step - run.step());
  const auto tuner_clock0 = Clock::now();
  run.after_chunk = [&](const InSituRun& r) {
    const auto now = Clock::now();
    if (tuner.tuning()) {
      const int before = tuner.threads();
      const int n = tuner.after_chunk(r.step(), r.particle_steps(), std::chrono::duration<double>(now - tuner_clock0).count());
      if (n != before) e.set_threads(n);
      if (tuner.decided()) progress.message("simulation on " + tuner.report());
    }
    const double since = std::chrono::duration<double>(now - last_progress).count();
    if (since <= 0.25) return;
    char extra[96];
    std::snprintf(extra, sizeof extra, "%zu particles left, %zu discharged", e.particle_count(), e.exits().size());
    progress.update("drain", e.time_s(), scene.sim.drain_time_s, (r.step() - last_progress_step) / since, extra);
    last_progress = now;
    last_progress_step = r.step();
  };
  const auto drain0 = Clock::now();
  run.advance(RunSchedule::kNoEnd);
  if (!run.error().empty()) {
    rec.error = run.error() + time_step_hint(scene.sim);
    progress.message("error: " + run.error());
  }
  progress.finish();
  rec.drain_wall_s = std::chrono::duration<double>(Clock::now() - drain0).count();
  const std::exception_ptr consumer_error = consumer_thread.close_and_join();
  pipeline::uninstall_stop_handlers();
  if (pipeline::stop_requested() && !consumer_error) {
    rec.interrupted = true;
    rec.interrupt_signal = pipeline::stop_signal();
  }

  record_drain(rec, scene, e, run, consumer, tuner, renderer, viewers);
  // The movie is closed now: a resumed run's two parts are joined.
  if (resume) {
    const std::string w = join_movies(out.path());
    if (!w.empty()) rec.warnings.push_back(w);
  }
  rec.discharge = analysis::fit_discharge(consumer.exit_times_s(), 0.0);  // t = 0 is the opening
  rec.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  rec.outputs = list_outputs(out, resume.has_value());
  write_summary(out, rec);
  out.commit_all();
  if (consumer_error) std::rethrow_exception(consumer_error);
  print_run_summary(rec, out.path(), g.quiet);
  if (resume) {
    // The resumed file was reopened in place; give it its final name if it still has the temporary one.
    const std::string p = resume->store_path, suffix = ".partial";
    if (p.size() > suffix.size() && p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0)
      std::filesystem::rename(p, p.substr(0, p.size() - suffix.size()));
  }
  if (!rec.error.empty()) return 3;
  return rec.interrupted ? exit_code_for_stop(rec.interrupt_signal) : 0;
}

}  // namespace silo::app
