// silo gui: the scene live in a window (GLFW + Dear ImGui), with the same pseudoimage and
// spacetime panel that render/ draws headless.
//
// Threads: the simulation thread steps the engine, samples the spacetime and feeds the tracker
// (so no column is ever lost), and offers a Frame to a Latest channel: the newest frame wins and
// the simulation never waits for drawing. The render thread draws frames offscreen (OSMesa) into
// an image that the window thread shows. GUI callbacks only queue commands for the simulation thread.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <sstream>
#include <thread>

#include "analysis/derived.h"
#include "analysis/spacetime.h"
#include "analysis/wave_tracker.h"
#include "app/commands.h"
#include "app/packing_cache.h"
#include "app/sampling.h"
#include "app/scene_file.h"
#include "app/spacetime_history.h"
#include "gui/display.h"
#include "gui/gui_window.h"
#include "pipeline/channel.h"
#include "render/frame_renderer.h"
#include "render/from_analysis.h"
#include "render/png_io.h"

namespace silo::app {
namespace {

// Commands from the window, applied by the simulation thread between chunks.
struct Commands {
  std::mutex m;
  bool running = false, step_once = false, open_outlet = false, quit = false;
  double gravity_g = NAN, modulus_pa = NAN;
};

struct LiveFrame {
  render::FrameInput input;
  gui::GuiReadout readout;
};

// --script "click:Open outlet;until:1.0;export:frame.png;quit": scripted interaction for tests and
// demos. click:W presses a widget (Play, Pause, Step, Open outlet, Export PNG, ...); until:T waits
// until the simulated time reaches T s; export:PATH writes the current frame as the Export button
// does; quit closes the window. At the end one line reports the time and the discharge count.
void run_script(gui::GuiWindow& window, gui::GuiControls& c, const std::string& script,
                const std::function<gui::GuiReadout()>& readout) {
  std::vector<std::string> steps;
  std::stringstream ss(script);
  for (std::string step; std::getline(ss, step, ';');)
    if (!step.empty()) steps.push_back(step);
  for (const std::string& step : steps) {
    const auto colon = step.find(':');
    const std::string verb = step.substr(0, colon), arg = colon == std::string::npos ? "" : step.substr(colon + 1);
    if (verb == "click") {
      window.script().click(arg);
      while (window.script().busy() && window.frame()) {
      }
    } else if (verb == "until") {
      const double t = std::stod(arg);
      const auto start = std::chrono::steady_clock::now();
      while (readout().time_s < t && window.frame())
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
  window.request_close();
  window.frame();
}

}  // namespace

int gui_command(const GlobalOptions& g, const std::string& scene_path, const std::vector<std::string>& sets,
                const std::string& script) {
  std::string why;
  if (!gui::display_available(&why)) {
    std::fprintf(stderr, "silo gui: %s\n", why.c_str());
    return 1;
  }
  Scene scene = load_scene(scene_path, sets);
  Progress progress(g.quiet);
  Prepared prep = prepare_settled(scene.sim, progress, !g.no_cache, /*open=*/false);
  sim::Engine& e = *prep.engine;
  e.reset_clock();

  Commands cmd;
  std::atomic<bool> done{false};
  const int w = 960, h = 720;
  // Set by the window thread, read by the simulation thread.
  std::atomic<double> vy_range{scene.render.vy_range_m_per_s > 0 ? scene.render.vy_range_m_per_s : render::default_vy_range_m_per_s(scene.sim)};
  std::atomic<double> zoom{1.0}, zoom_centre{0.5};
  std::mutex image_mutex;
  render::RgbImage latest_image;
  bool image_new = false;
  gui::GuiReadout latest_readout;
  pipeline::Channel<LiveFrame> frames(1, pipeline::ChannelMode::Latest);

  // Simulation thread.
  std::thread sim_thread([&] {
    analysis::SpacetimeSampler sampler(scene.sim.height_m, scene.output.bin_height_m, scene.sim.width_m, scene.sim.depth_m);
    analysis::WaveTracker tracker(sampler.heights_m(), tracker_config(scene));
    SpacetimeHistory history(sampler.heights_m(), 2048);
    const int chunk = sample_every_steps(scene);
    const int frame_steps = std::max(chunk, static_cast<int>(std::lround(0.02 / scene.sim.dt_s)));
    auto last = std::chrono::steady_clock::now();
    double rate = NAN;
    std::string message = "settled; press Open outlet to start the flow";
    try {
      while (!done) {
        bool running, step_once;
        {
          std::lock_guard lock(cmd.m);
          if (cmd.quit) break;
          if (cmd.open_outlet && !e.outlet_open()) {
            e.open_outlet();
            message = "outlet opened at t = " + std::to_string(e.time_s()) + " s";
          }
          cmd.open_outlet = false;
          if (std::isfinite(cmd.gravity_g)) e.set_gravity_g(cmd.gravity_g);
          if (std::isfinite(cmd.modulus_pa)) e.set_youngs_modulus(cmd.modulus_pa);
          cmd.gravity_g = cmd.modulus_pa = NAN;
          running = cmd.running;
          step_once = cmd.step_once;
          cmd.step_once = false;
        }
        if (!running && !step_once) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        } else {
          const auto t0 = std::chrono::steady_clock::now();
          for (int done_steps = 0; done_steps < frame_steps; done_steps += chunk) {
            e.step(chunk);
            sampler.sample(e.time_s(), e.particles().y, e.particles().vy, e.particles().radius);
          }
          rate = e.particle_count() * static_cast<double>(frame_steps) /
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          for (const auto& c : sampler.take_new_columns()) {
            tracker.add_column(c);
            history.add(c);
          }
        }
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last).count() < 0.05 && !step_once) continue;
        last = now;
        LiveFrame f;
        f.input = render::make_frame_input(e.snapshot(), scene.sim);
        f.input.time_s = e.time_s();
        const double range = vy_range.load();
        f.input.vy_min_m_per_s = -range;
        f.input.vy_max_m_per_s = range;
        if (zoom.load() > 1.0) {
          // A window of 1/zoom of the filled height, centred at the chosen fraction of it, full width.
          double top = 0;
          for (double y : f.input.y_m) top = std::max(top, y);
          const double h = (top + scene.sim.radius_m()) / zoom.load();
          const double yc = zoom_centre.load() * (top + scene.sim.radius_m());
          const double y0 = std::max(0.0, yc - 0.5 * h);
          f.input.zoom = render::WindowM{0.0, y0, scene.sim.width_m, y0 + h};
        }
        f.input.spacetime.times_s = history.times_s();
        f.input.spacetime.heights_m = history.heights_m();
        f.input.spacetime.vy_m_per_s = history.vy_m_per_s();
        f.input.spacetime.vmin_m_per_s = -range;
        f.input.spacetime.vmax_m_per_s = range;
        const std::vector<analysis::LiveFront> live = tracker.live_fronts();
        for (const auto& lf : live) f.input.fronts.push_back(render::to_front_mark(lf));
        f.input.labels.gravity_g = e.config().gravity_g;
        f.input.labels.youngs_modulus_pa = e.config().youngs_modulus_pa;
        f.input.labels.outlet_width_m = scene.sim.outlet_width_m;
        f.input.labels.gamma = analysis::derived(e.config()).gamma;
        f.input.labels.title = scene.name;
        auto& r = f.readout;
        r.time_s = e.time_s();
        r.step = e.step_count();
        r.particles = static_cast<std::int64_t>(e.particle_count());
        r.discharged = static_cast<std::int64_t>(e.exits().size());
        r.running = running;
        r.outlet_open = e.outlet_open();
        r.phase = e.outlet_open() ? "draining" : "settled, plug in";
        r.particle_steps_per_s = rate;
        r.fronts = static_cast<int>(live.size());
        r.message = message;
        frames.push(std::move(f));
      }
    } catch (const std::exception& ex) {
      std::lock_guard lock(image_mutex);
      latest_readout.message = std::string("error: ") + ex.what();
    }
    frames.close();
  });

  // Render thread: newest frame -> image.
  std::thread render_thread([&] {
    render::FrameRenderer renderer(w, h);
    while (auto f = frames.pop()) {
      render::RgbImage img;
      renderer.render(f->input, &img);
      std::lock_guard lock(image_mutex);
      latest_image = std::move(img);
      latest_readout = f->readout;
      image_new = true;
    }
  });

  gui::GuiControls c;
  c.initial.gravity_g = scene.sim.gravity_g;
  c.initial.youngs_modulus_pa = scene.sim.youngs_modulus_pa;
  c.initial.vy_min_m_per_s = -vy_range.load();
  c.initial.vy_max_m_per_s = vy_range.load();
  c.on_play = [&] { std::lock_guard l(cmd.m); cmd.running = true; };
  c.on_pause = [&] { std::lock_guard l(cmd.m); cmd.running = false; };
  c.on_step = [&] { std::lock_guard l(cmd.m); cmd.step_once = true; };
  c.on_open_outlet = [&] { std::lock_guard l(cmd.m); cmd.open_outlet = true; cmd.running = true; };
  c.on_gravity_g = [&](double v) { std::lock_guard l(cmd.m); cmd.gravity_g = v; };
  c.on_youngs_modulus_pa = [&](double v) { std::lock_guard l(cmd.m); cmd.modulus_pa = v; };
  c.on_color_range = [&](double lo, double hi) { vy_range = std::max(std::fabs(lo), std::fabs(hi)); };
  c.on_zoom = [&](double z, double centre) {
    zoom = std::max(1.0, z);
    zoom_centre = std::clamp(centre, 0.0, 1.0);
  };
  c.on_export_png = [&](const std::string& path, std::string* err) {
    std::lock_guard lock(image_mutex);
    return render::write_png(path, latest_image, err);
  };
  c.on_quit = [&] { std::lock_guard l(cmd.m); cmd.quit = true; };
  c.poll = [&](render::RgbImage* img, gui::GuiReadout* readout) {
    std::lock_guard lock(image_mutex);
    *readout = latest_readout;
    if (!image_new) return false;
    *img = latest_image;
    image_new = false;
    return true;
  };
  {
    gui::GuiWindow window(c, gui::GuiOptions{1280, 800, "silo: " + scene.name, script.empty()});
    if (script.empty()) {
      window.run();
    } else {
      run_script(window, c, script, [&] {
        std::lock_guard lock(image_mutex);
        return latest_readout;
      });
    }
  }
  {
    std::lock_guard l(cmd.m);
    cmd.quit = true;
  }
  done = true;
  sim_thread.join();
  frames.close();
  render_thread.join();
  return 0;
}

}  // namespace silo::app
