// silo_render_demo: timing and preview tool (not a test). Draws a synthetic silo with N particles at
// W x H for F frames and prints the median draw (build + VTK render + read-back), build-only, and
// PNG-encode times per frame. Options:
//   --n N  --size WxH  --frames F  --out DIR (write PNGs and movie.mp4 there)  --zoom x0,y0,x1,y1
//   --spacetime PATH (also write the whole-run spacetime image)
//   --overlay cpu|vtk (lines and text on the CPU, the default, or by VTK in OSMesa, to compare)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "render/demo/synthetic_scene.h"
#include "render/frame_builder.h"
#include "render/frame_renderer.h"
#include "render/mp4_writer.h"
#include "render/offscreen_context.h"
#include "render/png_io.h"

using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

static double cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  int n = 30000, w = 1920, h = 1080, frames = 10;
  std::string out, spacetime;
  std::optional<silo::render::WindowM> zoom;
  silo::render::Overlay overlay = silo::render::Overlay::cpu;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--n") n = std::atoi(next());
    else if (a == "--size") std::sscanf(next(), "%dx%d", &w, &h);
    else if (a == "--frames") frames = std::atoi(next());
    else if (a == "--out") out = next();
    else if (a == "--spacetime") spacetime = next();
    else if (a == "--overlay") overlay = std::string(next()) == "vtk" ? silo::render::Overlay::vtk : silo::render::Overlay::cpu;
    else if (a == "--zoom") {
      silo::render::WindowM z;
      if (std::sscanf(next(), "%lf,%lf,%lf,%lf", &z.x0_m, &z.y0_m, &z.x1_m, &z.y1_m) == 4) zoom = z;
    } else {
      std::fprintf(stderr, "usage: %s [--n N] [--size WxH] [--frames F] [--out DIR] [--zoom x0,y0,x1,y1] "
                           "[--spacetime PATH] [--overlay cpu|vtk]\n", argv[0]);
      return 2;
    }
  }
  silo::render::FrameRenderer renderer(w, h, overlay);
  silo::render::Mp4Writer movie;
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    if (!movie.open(out + "/movie.mp4", w, h, {})) std::fprintf(stderr, "%s\n", movie.error().c_str());
  }
  silo::render::PngWriter pngs(out.empty() ? std::filesystem::temp_directory_path().string() + "/silo_render_demo"
                                           : out);
  std::vector<double> draw_ms, draw_cpu_ms, build_ms, png_ms, mp4_ms;
  silo::render::FrameInput in;
  silo::render::RgbImage img;
  silo::render::DrawList scratch;
  for (int f = 0; f < frames; ++f) {
    const double t = 4.0 + 0.1 * f;
    silo::render::demo::make_synthetic_scene(&in, n, t);
    in.spacetime.t_axis_max_s = 10.0;
    in.zoom = zoom;
    auto t0 = Clock::now();
    silo::render::build_frame(in, w, h, &scratch);
    build_ms.push_back(ms_since(t0));
    t0 = Clock::now();
    const double c0 = cpu_ms();
    renderer.render(in, &img);
    draw_ms.push_back(ms_since(t0));
    draw_cpu_ms.push_back(cpu_ms() - c0);
    t0 = Clock::now();
    if (pngs.write(img).empty()) std::fprintf(stderr, "%s\n", pngs.error().c_str());
    png_ms.push_back(ms_since(t0));
    if (movie.is_open()) {
      t0 = Clock::now();
      movie.write(img);
      mp4_ms.push_back(ms_since(t0));
    }
  }
  if (movie.is_open() && !movie.close()) std::fprintf(stderr, "%s\n", movie.error().c_str());
  std::printf("particles %d, %dx%d, %d frames, overlay %s\n", n, w, h, frames,
              overlay == silo::render::Overlay::vtk ? "vtk" : "cpu");
  std::printf("median draw (build + render + read-back): %.1f ms\n", median(draw_ms));
  std::printf("median draw CPU time (all threads):        %.1f ms\n", median(draw_cpu_ms));
  std::printf("median build (CPU DrawList only):         %.1f ms\n", median(build_ms));
  std::printf("median PNG encode + write:                %.1f ms\n", median(png_ms));
  if (!mp4_ms.empty()) std::printf("median MP4 pipe write:                    %.1f ms\n", median(mp4_ms));
  if (!spacetime.empty()) {
    std::string err;
    if (!silo::render::write_spacetime_png(spacetime, in.spacetime, in.fronts, in.labels, 1600, 900, &err))
      std::fprintf(stderr, "%s\n", err.c_str());
  }
  return 0;
}
