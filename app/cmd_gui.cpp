// silo gui: the scene live in a window (GLFW + Dear ImGui), with the same pseudoimage and
// spacetime panel that render/ draws headless.
//
// Threads: the simulation thread advances an open-ended InSituRun (app/run/) frame by frame, which
// steps the engine and samples the spacetime; its frames feed the tracker and the panel's history
// (so no column is ever lost). Between frames it applies the window's commands and offers a
// LiveFrame to a Latest channel: the newest frame wins and the simulation never waits for drawing. The render thread draws frames offscreen (OSMesa) into
// an image that the window thread shows. GUI callbacks only queue commands for the simulation thread.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>

#include "analysis/discharge.h"
#include "analysis/wave_tracker.h"
#include "app/commands.h"
#include "app/memory_budget.h"
#include "app/pipeline/signals.h"
#include "app/packing_cache.h"
#include "app/render_output.h"
#include "app/run/in_situ_run.h"
#include "app/run_consumer.h"
#include "app/sampling.h"
#include "app/scene_file.h"
#include "app/spacetime_history.h"
#include "gui/display.h"
#include "gui/gui_window.h"
#include "pipeline/channel.h"
#include "render/frame_renderer.h"
#include "render/from_analysis.h"
#include "render/png_io.h"
#include "sim/engine.h"

namespace silo::app {
namespace {

// Commands from the window, applied by the simulation thread between frames.
struct Commands {
  std::mutex m;
  bool running = false, step_once = false, open_outlet = false, quit = false;
  double gravity_g = NAN, modulus_pa = NAN;

  struct Taken {
    bool quit, running, step_once;
    double opened_at_s;  // the time the outlet was opened by this call, NaN if it was not
  };
  // Applies the queued live changes to the engine (open the outlet, set gravity or modulus) and
  // takes what the simulation thread does next.
  Taken apply(sim::Engine& e, std::string* message) {
    std::lock_guard lock(m);
    if (quit) return {true, false, false, NAN};
    double opened_at = NAN;
    if (open_outlet && !e.outlet_open()) {
      e.open_outlet();
      opened_at = e.time_s();
      *message = "outlet opened at t = " + std::to_string(e.time_s()) + " s";
    }
    open_outlet = false;
    if (std::isfinite(gravity_g)) e.set_gravity_g(gravity_g);
    if (std::isfinite(modulus_pa)) e.set_youngs_modulus(modulus_pa);
    gravity_g = modulus_pa = NAN;
    const Taken t{false, running, step_once, opened_at};
    step_once = false;
    return t;
  }
};

struct LiveFrame {
  render::FrameInput input;
  gui::GuiReadout readout;
};

// The same live numbers as silo run: the trackers' report and the discharge fit into the readout, each
// "unresolved (reason)" until it can be measured.
void set_measured(const analysis::Measured& m, double* value, double* error, std::string* reason) {
  *value = m.resolved ? m.value : NAN;
  *error = m.resolved ? m.error : NAN;
  *reason = m.resolved ? "" : m.reason;
}

void fill_wave_readout(const analysis::RunWaves& w, const analysis::RateFit& d, gui::GuiReadout* r) {
  set_measured(w.flow.speed_m_per_s, &r->wave_speed_m_per_s, &r->wave_speed_err_m_per_s, &r->wave_speed_reason);
  set_measured(w.flow.frequency_hz, &r->frequency_hz, &r->frequency_err_hz, &r->frequency_reason);
  set_measured(w.flow.wavelength_m, &r->wavelength_m, &r->wavelength_err_m, &r->wavelength_reason);
  r->fronts = w.flow.n_fronts;
  r->fronts_live = 0;
  for (const auto& f : w.flow.fronts) r->fronts_live += f.live ? 1 : 0;
  set_measured(w.static_front.speed_m_per_s, &r->static_speed_m_per_s, &r->static_speed_err_m_per_s,
               &r->static_speed_reason);
  r->static_fronts = w.static_front.n_fronts;
  r->discharge_rate_per_s = d.valid ? d.rate_per_s : NAN;
  r->discharge_rate_err_per_s = d.valid ? d.rate_err_per_s : NAN;
  r->discharge_reason = d.valid ? "" : d.reason;
}

// The frame the window shows: the particles (in a zoom window of 1/zoom of the filled height,
// centred at zoom_centre of it, when zoom > 1), the live spacetime panel, and the labels with the
// live gravity and modulus.
render::FrameInput live_frame_input(const sim::Engine& e, const Scene& scene, const SpacetimeHistory& history, double range,
                                    double zoom, double zoom_centre) {
  render::FrameInput in = render::make_frame_input(e.snapshot(), scene.sim);
  in.time_s = e.time_s();
  in.vy_min_m_per_s = -range;
  in.vy_max_m_per_s = range;
  if (zoom > 1.0) {
    double top = 0;
    for (double y : in.y_m) top = std::max(top, y);
    const double h = (top + scene.sim.radius_m()) / zoom;
    const double yc = zoom_centre * (top + scene.sim.radius_m());
    const double y0 = std::max(0.0, yc - 0.5 * h);
    in.zoom = render::WindowM{0.0, y0, scene.sim.width_m, y0 + h};
  }
  in.spacetime.times_s = history.times_s();
  in.spacetime.heights_m = history.heights_m();
  in.spacetime.vy_m_per_s = history.vy_m_per_s();
  in.spacetime.vmin_m_per_s = -range;
  in.spacetime.vmax_m_per_s = range;
  Scene live = scene;
  live.sim = e.config();
  in.labels = scene_labels(live);
  return in;
}

// --script "click:Open outlet;until:1.0;export:frame.png;quit": scripted interaction for tests and
// demos. click:W presses a widget (Play, Pause, Step, Open outlet, Export PNG, ...); until:T waits
// until the simulated time reaches T s; export:PATH writes the current frame as the Export button
// does; quit closes the window. At the end one line reports the time and the discharge count.
// The script is read and checked before any thread starts (a bad step used to throw inside the
// window's loop, with the simulation and render threads running: std::terminate, exit 134).
struct ScriptStep {
  std::string text, verb, arg;
  double until_s = 0;
};

std::vector<ScriptStep> parse_script(const std::string& script) {
  std::vector<ScriptStep> steps;
  std::stringstream ss(script);
  for (std::string text; std::getline(ss, text, ';');) {
    if (text.empty()) continue;
    ScriptStep s;
    s.text = text;
    const auto colon = text.find(':');
    s.verb = text.substr(0, colon);
    s.arg = colon == std::string::npos ? "" : text.substr(colon + 1);
    if (s.verb == "until") {
      std::size_t used = 0;
      try {
        s.until_s = std::stod(s.arg, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != s.arg.size() || !std::isfinite(s.until_s) || s.until_s < 0)
        throw std::runtime_error("--script: step '" + text + "': until needs a time in seconds, e.g. until:1.5");
    } else if (s.verb == "export") {
      if (s.arg.empty()) throw std::runtime_error("--script: step '" + text + "': export needs a path, e.g. export:frame.png");
      const std::filesystem::path parent = std::filesystem::absolute(s.arg).parent_path();
      std::error_code ec;
      if (!std::filesystem::is_directory(parent, ec))
        throw std::runtime_error("--script: step '" + text + "': the folder " + parent.string() + " does not exist");
    } else if (s.verb == "click") {
      if (s.arg.empty()) throw std::runtime_error("--script: step '" + text + "': click needs a widget, e.g. click:Open outlet");
    } else if (s.verb != "quit") {
      throw std::runtime_error("--script: unknown step '" + text + "' (click:W, until:T, export:PATH, quit)");
    }
    steps.push_back(s);
  }
  return steps;
}

void run_script(gui::GuiWindow& window, gui::GuiControls& c, const std::vector<ScriptStep>& steps,
                const std::function<gui::GuiReadout()>& readout) {
  for (const ScriptStep& st : steps) {
    if (pipeline::stop_requested()) break;
    const std::string& verb = st.verb;
    const std::string& arg = st.arg;
    const std::string& step = st.text;
    if (verb == "click") {
      window.script().click(arg);
      while (window.script().busy() && !pipeline::stop_requested() && window.frame()) {
      }
    } else if (verb == "until") {
      const double t = st.until_s;
      const auto start = std::chrono::steady_clock::now();
      while (readout().time_s < t && !pipeline::stop_requested() && window.frame())
        if (std::chrono::steady_clock::now() - start > std::chrono::minutes(5)) throw std::runtime_error("--script: timed out at " + step);
    } else if (verb == "export") {
      std::string err;
      if (!c.on_export_png(arg, &err)) throw std::runtime_error("--script: export " + arg + " failed: " + err);
    } else if (verb == "quit") {
      break;
    } else {
      throw std::runtime_error("--script: unknown step '" + step + "' (click:W, until:T, export:PATH, quit)");
    }
  }
  const gui::GuiReadout r = readout();
  std::printf("silo gui: t = %.3f s, outlet %s, discharged %lld, particles %lld\n", r.time_s, r.outlet_open ? "open" : "closed",
              static_cast<long long>(r.discharged), static_cast<long long>(r.particles));
  std::printf("silo gui: discharge rate %s\n",
              gui::measured_text(r.discharge_rate_per_s, r.discharge_rate_err_per_s, "/s", r.discharge_reason).c_str());
  std::printf("silo gui: flow waves: %d fronts (%d live); speed %s; frequency %s; wavelength %s\n", r.fronts, r.fronts_live,
              gui::measured_text(r.wave_speed_m_per_s, r.wave_speed_err_m_per_s, "m/s", r.wave_speed_reason).c_str(),
              gui::measured_text(r.frequency_hz, r.frequency_err_hz, "Hz", r.frequency_reason).c_str(),
              gui::measured_text(r.wavelength_m, r.wavelength_err_m, "m", r.wavelength_reason).c_str());
  std::printf("silo gui: static front: %d fronts; speed %s\n", r.static_fronts,
              gui::measured_text(r.static_speed_m_per_s, r.static_speed_err_m_per_s, "m/s", r.static_speed_reason).c_str());
  std::fflush(stdout);
  window.request_close();
  window.frame();
}

}  // namespace

namespace {

// What the GUI's three threads share: the commands (window -> simulation), the view settings, the
// newest frame (simulation -> render) and the newest image and readout (render -> window).
struct GuiShared {
  Commands cmd;
  std::atomic<bool> done{false};
  std::atomic<double> vy_range{1.0};  // set by the window thread, read by the simulation thread
  std::atomic<double> zoom{1.0}, zoom_centre{0.5};
  std::mutex image_mutex;
  render::RgbImage latest_image;  // guarded by image_mutex, as the two below
  bool image_new = false;
  gui::GuiReadout latest_readout;
  pipeline::Channel<LiveFrame> frames{1, pipeline::ChannelMode::Latest};
};

// The simulation thread: applies the window's commands, steps the run 0.02 s per drawn frame while it
// runs, and publishes a frame with the live readout at most every 0.05 s. The trackers and exit times
// are silo run's (a RunConsumer without sinks) from the opening on: silo run's clock starts at the
// opening, the GUI's at the settled packing, so they are told when it was.
void simulation_loop(GuiShared& sh, InSituRun& run, const Scene& scene) {
  sim::Engine& e = run.engine();
  std::unique_ptr<RunConsumer> waves;
  double t_open = NAN;
  std::int64_t columns_seen = 0, columns_reported = -1;
  SpacetimeHistory history(run.heights_m(), 2048);
  run.add_feed([&](Frame f) {
    for (const auto& c : f.columns) history.add(c);
    if (waves) {
      waves->consume(f);
      columns_seen += static_cast<std::int64_t>(f.columns.size());
    }
  });
  // The report (both trackers' global estimators) costs more as the record grows: it is taken again
  // when new columns came in and the last one took at most a fifth of the wall time since.
  analysis::RunWaves report;
  analysis::RateFit discharge;
  double report_cost_s = 0;
  auto last_report = std::chrono::steady_clock::now();
  // Steps per drawn frame: 0.02 s, in whole sample chunks.
  const int chunk = run.schedule().sample_every;
  const std::int64_t frame_steps = (std::max(chunk, static_cast<int>(std::lround(0.02 / scene.sim.dt_s))) + chunk - 1) / chunk * chunk;
  auto last = std::chrono::steady_clock::now();
  double rate = NAN;
  std::string message = "settled; press Open outlet to start the flow";
  try {
    while (!sh.done) {
      const Commands::Taken next = sh.cmd.apply(e, &message);
      if (next.quit) break;
      const bool running = next.running, step_once = next.step_once;
      if (std::isfinite(next.opened_at_s) && !waves) {
        Scene live = scene;
        live.sim = e.config();
        t_open = next.opened_at_s;
        waves = std::make_unique<RunConsumer>(live, run.heights_m(), t_open);
      }
      if (!running && !step_once) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      } else {
        const double particle_steps0 = run.particle_steps(), wall0 = run.stepping_wall_s();
        run.advance(run.step() + frame_steps);
        if (!run.error().empty()) throw sim::SimError(run.error());
        rate = (run.particle_steps() - particle_steps0) / (run.stepping_wall_s() - wall0);
      }
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() < 0.05 && !step_once) continue;
      last = now;
      LiveFrame f;
      f.input = live_frame_input(e, scene, history, sh.vy_range.load(), sh.zoom.load(), sh.zoom_centre.load());
      auto& r = f.readout;
      if (waves) {
        const double since = std::chrono::duration<double>(now - last_report).count();
        if (columns_seen != columns_reported && (since >= 5 * report_cost_s || step_once)) {
          const auto t0 = std::chrono::steady_clock::now();
          report = waves->trackers().report();
          discharge = analysis::fit_discharge(waves->exit_times_s(), t_open);
          last_report = std::chrono::steady_clock::now();
          report_cost_s = std::chrono::duration<double>(last_report - t0).count();
          columns_reported = columns_seen;
        }
        mark_waves(report, &f.input);
        fill_wave_readout(report, discharge, &r);
      }
      r.time_s = e.time_s();
      r.step = e.step_count();
      r.particles = static_cast<std::int64_t>(e.particle_count());
      r.discharged = static_cast<std::int64_t>(e.exits().size());
      r.running = running;
      r.outlet_open = e.outlet_open();
      r.phase = e.outlet_open() ? "draining" : "settled, plug in";
      r.particle_steps_per_s = rate;
      r.message = message;
      sh.frames.push(std::move(f));
    }
  } catch (const std::exception& ex) {
    std::lock_guard lock(sh.image_mutex);
    sh.latest_readout.message = std::string("error: ") + ex.what();
  }
  sh.frames.close();
}

// The render thread: the newest frame -> the newest image.
void render_loop(GuiShared& sh, int width_px, int height_px) {
  render::FrameRenderer renderer(width_px, height_px);
  while (auto f = sh.frames.pop()) {
    render::RgbImage img;
    renderer.render(f->input, &img);
    std::lock_guard lock(sh.image_mutex);
    sh.latest_image = std::move(img);
    sh.latest_readout = f->readout;
    sh.image_new = true;
  }
}

// The window's controls, each a command to the simulation thread or a view setting.
gui::GuiControls window_controls(GuiShared& sh, const Scene& scene) {
  gui::GuiControls c;
  c.initial.gravity_g = scene.sim.gravity_g;
  c.initial.youngs_modulus_pa = scene.sim.youngs_modulus_pa;
  c.initial.vy_min_m_per_s = -sh.vy_range.load();
  c.initial.vy_max_m_per_s = sh.vy_range.load();
  Commands& cmd = sh.cmd;
  c.on_play = [&cmd] { std::lock_guard l(cmd.m); cmd.running = true; };
  c.on_pause = [&cmd] { std::lock_guard l(cmd.m); cmd.running = false; };
  c.on_step = [&cmd] { std::lock_guard l(cmd.m); cmd.step_once = true; };
  c.on_open_outlet = [&cmd] { std::lock_guard l(cmd.m); cmd.open_outlet = true; cmd.running = true; };
  c.on_gravity_g = [&cmd](double v) { std::lock_guard l(cmd.m); cmd.gravity_g = v; };
  c.on_youngs_modulus_pa = [&cmd](double v) { std::lock_guard l(cmd.m); cmd.modulus_pa = v; };
  c.on_color_range = [&sh](double lo, double hi) { sh.vy_range = std::max(std::fabs(lo), std::fabs(hi)); };
  c.on_zoom = [&sh](double z, double centre) {
    sh.zoom = std::max(1.0, z);
    sh.zoom_centre = std::clamp(centre, 0.0, 1.0);
  };
  c.on_export_png = [&sh](const std::string& path, std::string* err) {
    std::lock_guard lock(sh.image_mutex);
    return render::write_png(path, sh.latest_image, err);
  };
  c.on_quit = [&cmd] { std::lock_guard l(cmd.m); cmd.quit = true; };
  c.poll = [&sh](render::RgbImage* img, gui::GuiReadout* readout) {
    std::lock_guard lock(sh.image_mutex);
    *readout = sh.latest_readout;
    if (!sh.image_new) return false;
    *img = sh.latest_image;
    sh.image_new = false;
    return true;
  };
  return c;
}

}  // namespace

// silo gui: settle, then three threads around the run (simulation_loop, render_loop, the window) until
// the window closes, the script ends or a signal comes.
int gui_command(const GlobalOptions& g, const std::string& scene_path, const std::vector<std::string>& sets,
                const std::string& script) {
  std::string why;
  if (!gui::display_available(&why)) {
    std::fprintf(stderr, "silo gui: %s\n", why.c_str());
    return 1;
  }
  Scene scene = load_scene(scene_path, sets);
  check_run_memory(scene, true);
  const std::vector<ScriptStep> steps = parse_script(script);  // a bad script is refused before anything starts
  Progress progress(g.quiet);
  // Ctrl-C or SIGTERM, in the settle or in the window, closes the window and ends as silo run does
  // (130 / 143); before, SIGINT killed the GUI at once.
  pipeline::install_stop_handlers();
  Prepared prep;
  try {
    prep = prepare_settled(scene.sim, progress, !g.no_cache, /*open=*/false);
  } catch (const SettleInterrupted&) {
    pipeline::uninstall_stop_handlers();
    std::fprintf(stderr, "silo gui: interrupted while settling\n");
    return exit_code_for_stop(pipeline::stop_signal());
  }
  prep.engine->reset_clock();
  // Open-ended: a sample every chunk from the start, each one's column in a data frame.
  RunSchedule schedule;
  schedule.sample_every = sample_every_steps(scene);
  schedule.data_every = schedule.sample_every;
  InSituRun run(scene, std::move(prep.engine), std::move(schedule));

  GuiShared sh;
  sh.vy_range = vy_range_m_per_s(scene);
  std::thread sim_thread([&] { simulation_loop(sh, run, scene); });
  std::thread render_thread([&] { render_loop(sh, 960, 720); });
  gui::GuiControls c = window_controls(sh, scene);
  // Whatever ends the window (its close, the script's end, or an error: a failed glfwInit, an export
  // that cannot be written), the threads are stopped and joined before the error goes on.
  auto stop_threads = [&] {
    {
      std::lock_guard l(sh.cmd.m);
      sh.cmd.quit = true;
    }
    sh.done = true;
    sim_thread.join();
    sh.frames.close();
    render_thread.join();
  };
  try {
    gui::GuiWindow window(c, gui::GuiOptions{1280, 800, "silo: " + scene.name, script.empty()});
    if (script.empty()) {
      while (window.frame())
        if (pipeline::stop_requested()) window.request_close();
    } else {
      run_script(window, c, steps, [&] {
        std::lock_guard lock(sh.image_mutex);
        return sh.latest_readout;
      });
    }
  } catch (...) {
    stop_threads();
    pipeline::uninstall_stop_handlers();
    throw;
  }
  stop_threads();
  pipeline::uninstall_stop_handlers();
  if (pipeline::stop_requested()) {
    std::fprintf(stderr, "silo gui: interrupted; the window closed\n");
    return exit_code_for_stop(pipeline::stop_signal());
  }
  return 0;
}

}  // namespace silo::app
