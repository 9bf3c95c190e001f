// Pixel checks on rendered frames that need no baseline: a particle's colour is the map's colour for
// its vy, a synthetic front lies along its line, the cursor marks the current time, frames repeat.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/colormap.h"
#include "render/demo/synthetic_scene.h"
#include "render/frame_renderer.h"
#include "render/offscreen_context.h"
#include "render/scene_drawer.h"
#include "sim/config.h"

using namespace silo::render;

namespace {

// Pixel of the top-down image at y-up pixel coordinates (px, py).
const std::uint8_t* pixel(const RgbImage& img, double px, double py) {
  return img.at(static_cast<int>(px), img.height - 1 - static_cast<int>(py));
}

FrameInput silo_with_particles() {
  FrameInput in;
  in.width_m = 20.0;
  in.height_m = 60.0;
  in.outlet_width_m = 5.0;
  in.fill_height_m = 30.0;
  // Four discs (r = 1 m) of known vy well inside the silo; colour range ±2 m/s.
  in.x_m = {5.0, 15.0, 5.0, 15.0};
  in.y_m = {8.0, 8.0, 20.0, 20.0};
  in.vy_m_per_s = {-2.0, 2.0, -0.7, 0.3};
  in.radius_m.assign(4, 1.0);
  return in;
}

}  // namespace

TEST(Pixels, ParticleHasTheColourOfItsVelocity) {
  FrameRenderer r(640, 360);
  const FrameInput in = silo_with_particles();
  RgbImage img;
  const Layout L = r.render(in, &img);
  const ColorMap& m = ColorMap::cool_warm();
  for (std::size_t p = 0; p < in.size(); ++p) {
    double px, py;
    ASSERT_TRUE(L.silo.to_pixel(in.x_m[p], in.y_m[p], &px, &py));
    const Rgb8 want = m.map(in.vy_m_per_s[p], -2.0, 2.0);
    const std::uint8_t* got = pixel(img, px, py);
    EXPECT_EQ(got[0], want.r) << "particle " << p;
    EXPECT_EQ(got[1], want.g) << "particle " << p;
    EXPECT_EQ(got[2], want.b) << "particle " << p;
  }
  // vy = -2 m/s is the cold end of the range: Moreland's (59, 76, 192); +2 m/s the warm end (180, 4, 38).
  double px, py;
  L.silo.to_pixel(5.0, 8.0, &px, &py);
  EXPECT_NEAR(pixel(img, px, py)[2], 192, 1);
  L.silo.to_pixel(15.0, 8.0, &px, &py);
  EXPECT_NEAR(pixel(img, px, py)[0], 180, 1);
}

TEST(Pixels, SyntheticFrontLiesAlongItsLine) {
  // A uniform field (vy = 0, the light-grey centre of the map) and one live front
  //   h(t) = 5 m + 4 m/s (t - 1 s), drawn from t = 1 s to now (t = 8 s, h = 33 m).
  FrameInput in;
  in.time_s = 8.0;
  in.spacetime.t_axis_max_s = 10.0;
  for (int i = 0; i <= 100; ++i) in.spacetime.times_s.push_back(0.1 * i);
  for (int j = 0; j < 40; ++j) in.spacetime.heights_m.push_back(j + 0.5);
  in.spacetime.vy_m_per_s.assign(in.spacetime.times_s.size() * in.spacetime.heights_m.size(), 0.0f);
  in.spacetime.vmin_m_per_s = -1;
  in.spacetime.vmax_m_per_s = 1;
  FrontMark f;
  f.id = 1;
  f.birth_time_s = 1.0;
  f.birth_height_m = 5.0;
  f.speed_m_per_s = 4.0;
  f.speed_err_m_per_s = 0.1;
  f.last_time_s = 8.0;
  f.current_height_m = 33.0;
  f.live = true;
  in.fronts = {f};
  FrameRenderer r(960, 540);
  RgbImage img;
  const Layout L = r.render(in, &img);
  const SpacetimeView& v = L.spacetime;
  // In each sampled column, the darkest pixel of the panel must be within 2 px of the line's y.
  int checked = 0;
  for (double t = 1.5; t <= 6.5; t += 0.5) {
    const int x = static_cast<int>(v.x_of(t));
    const double want_y = v.y_of(5.0 + 4.0 * (t - 1.0));
    int best_j = -1, best = 1000;
    for (int j = v.px.y0 + 2; j < v.px.y1 - 2; ++j) {
      const std::uint8_t* p = img.at(x, img.height - 1 - j);
      const int s = p[0] + p[1] + p[2];
      if (s < best) {
        best = s;
        best_j = j;
      }
    }
    EXPECT_LT(best, 3 * 120) << "no line found at t = " << t;
    EXPECT_NEAR(best_j + 0.5, want_y, 2.0) << "t = " << t;
    ++checked;
  }
  EXPECT_EQ(checked, 11);
  // Before the front's birth (t = 0.5 s) the column holds only the field colour.
  const int x0 = static_cast<int>(v.x_of(0.5));
  const Rgb8 grey = ColorMap::cool_warm().map(0.0, -1, 1);
  for (int j = v.px.y0 + 2; j < v.px.y1 - 2; ++j) EXPECT_EQ(img.at(x0, img.height - 1 - j)[0], grey.r) << j;
}

TEST(Pixels, CursorMarksTheCurrentTime) {
  FrameInput in;
  in.time_s = 3.0;
  in.spacetime.t_axis_max_s = 6.0;
  in.spacetime.times_s = {0.0, 1.0, 2.0, 3.0};
  in.spacetime.heights_m = {5.0, 15.0};
  in.spacetime.vy_m_per_s.assign(8, 0.0f);
  FrameRenderer r(640, 360);
  RgbImage img;
  const Layout L = r.render(in, &img);
  const double x = L.spacetime.x_of(3.0);
  const double y = 0.5 * (L.spacetime.px.y0 + L.spacetime.px.y1);
  // The cursor is dark green (0, 110, 40): green dominates red and blue within a pixel of x.
  bool found = false;
  for (int dx = -1; dx <= 1; ++dx) {
    const std::uint8_t* p = pixel(img, x + dx, y);
    found = found || (p[1] > p[0] + 40 && p[1] > p[2] + 40);
  }
  EXPECT_TRUE(found);
}

TEST(Pixels, SameSceneAndTimeGiveTheSameImage) {
  FrameInput in;
  demo::make_synthetic_scene(&in, 800, 3.0, 0.05);
  RgbImage a, b, c;
  {
    FrameRenderer r(480, 270);
    r.render(in, &a);
    r.render(in, &b);  // again in the same context
  }
  FrameRenderer r2(480, 270);  // and in a fresh one
  r2.render(in, &c);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, c.rgb);
}

namespace {

// Share of pixels whose channels differ by more than 12 levels.
double share_differing(const RgbImage& a, const RgbImage& b) {
  long differ = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.rgb[i + c] - b.rgb[i + c]));
    differ += d > 12 ? 1 : 0;
  }
  return static_cast<double>(differ) / (a.width * a.height);
}

// Marks: the pixels of labels, ticks, frames and front lines, i.e. those that differ from the canvas
// under them (base, the frame without overlays) by more than 40 levels in a channel.
std::vector<char> mark_mask(const RgbImage& img, const RgbImage& base) {
  std::vector<char> m(static_cast<std::size_t>(img.width) * img.height);
  for (std::size_t i = 0; i < m.size(); ++i)
    for (int c = 0; c < 3; ++c) m[i] |= std::abs(img.rgb[3 * i + c] - base.rgb[3 * i + c]) > 40;
  return m;
}

// Share of a's marks with a mark of b within r pixels (Chebyshev distance).
double ink_matched_within(const RgbImage& a, const RgbImage& b, const RgbImage& base, int r) {
  const auto ma = mark_mask(a, base), mb = mark_mask(b, base);
  long ink = 0, matched = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (!ma[static_cast<std::size_t>(y) * a.width + x]) continue;
      ++ink;
      bool hit = false;
      for (int dy = -r; dy <= r && !hit; ++dy)
        for (int dx = -r; dx <= r && !hit; ++dx) {
          const int xx = x + dx, yy = y + dy;
          hit = xx >= 0 && yy >= 0 && xx < a.width && yy < a.height && mb[static_cast<std::size_t>(yy) * a.width + xx];
        }
      matched += hit;
    }
  return ink > 0 ? static_cast<double>(matched) / ink : 0.0;
}

}  // namespace

TEST(Pixels, WindowPathShowsTheSameFrameAsTheHeadlessComposite) {
  // A VTK window shows the canvas as a vtkImageActor; the VTK overlay composites it on the CPU.
  // Both must give the same picture: canvas pixels exactly, text edges within blending rounding.
  FrameInput in;
  demo::make_synthetic_scene(&in, 600, 2.0, 0.05);
  RgbImage headless, window;
  {
    FrameRenderer r(480, 270, Overlay::vtk);
    r.render(in, &headless);
  }
  OffscreenContext ctx(480, 270);
  SceneDrawer drawer(ctx.renderer());  // canvas in the scene, as in a window
  drawer.draw_frame(in, 480, 270);
  ctx.render();
  ctx.read(&window);
  EXPECT_LT(share_differing(headless, window), 0.002);
}

TEST(Pixels, CpuOverlayPutsEveryMarkWhereVtkDoes) {
  // The CPU overlay (line_raster, text_raster) against the VTK one it replaced: the canvas layers are
  // the same, and every dark pixel of a label, tick, frame or front line lies within 2 px of one in
  // the other image (the fonts' own placement rules differ by up to a pixel; antialiasing differs).
  // Marks are found against the canvas alone (build_frame without overlays).
  FrameInput in;
  demo::make_synthetic_scene(&in, 600, 2.0, 0.05);
  RgbImage cpu, vtk;
  FrameRenderer(480, 270, Overlay::cpu).render(in, &cpu);
  FrameRenderer(480, 270, Overlay::vtk).render(in, &vtk);
  DrawList list;
  build_frame(in, 480, 270, &list);
  RgbImage base;
  canvas_to_image(list.canvas, &base);
  const double cpu_in_vtk = ink_matched_within(cpu, vtk, base, 2), vtk_in_cpu = ink_matched_within(vtk, cpu, base, 2);
  EXPECT_GT(cpu_in_vtk, 0.99) << vtk_in_cpu;
  EXPECT_GT(vtk_in_cpu, 0.98);
  // Not a trivial match: shifted by 5 px on both axes, the marks no longer line up.
  RgbImage shifted = cpu;
  for (int y = 0; y < cpu.height; ++y)
    for (int x = 0; x < cpu.width; ++x)
      std::copy_n(cpu.at(std::max(0, x - 5), std::max(0, y - 5)), 3, shifted.at(x, y));
  EXPECT_LT(ink_matched_within(shifted, vtk, base, 2), 0.7);
  // Away from the marks the two are the same picture.
  EXPECT_LT(share_differing(cpu, vtk), 0.06);
}

// The walls are drawn from the scene's wall list (sim/walls/): a hopper's inclined walls run from the
// outlet's edges up to the side walls, and its floor beside the outlet is gone; the flat silo keeps the
// four segments it always had.
TEST(Pixels, AHoppersInclinedWallsAreDrawnWhereTheyAre) {
  silo::sim::SimConfig cfg;
  cfg.width_m = 20;
  cfg.height_m = 60;
  cfg.outlet_width_m = 4;
  FrameInput flat = silo_with_particles();
  flat.set_scene(cfg);
  ASSERT_EQ(flat.wall_segments_m.size(), 4u);
  EXPECT_EQ(flat.wall_segments_m[2], (std::array<double, 4>{0, 0, 8, 0}));  // the floor left of the outlet
  cfg.hopper_half_angle_deg = 30;
  FrameInput in = silo_with_particles();
  in.x_m = {10.0};
  in.y_m = {30.0};
  in.vy_m_per_s = {0.0};
  in.radius_m = {1.0};
  in.set_scene(cfg);
  const double h = 8.0 / std::tan(M_PI / 6);
  ASSERT_EQ(in.wall_segments_m.size(), 4u);  // two side walls from h up, two inclines, no floor
  EXPECT_NEAR(in.wall_segments_m[0][1], h, 1e-9);
  EXPECT_EQ(in.wall_segments_m[2], (std::array<double, 4>{8, 0, 0, h}));
  FrameRenderer r(640, 360);
  RgbImage img;
  const Layout L = r.render(in, &img);
  // Dark ink within 2 px of the left incline's midpoint (4, h/2), and of the right one's (16, h/2).
  for (const double x : {4.0, 16.0}) {
    double px, py;
    ASSERT_TRUE(L.silo.to_pixel(x, 0.5 * h, &px, &py));
    int dark = 0;
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy) {
        const std::uint8_t* p = pixel(img, px + dx, py + dy);
        dark += p[0] < 90 && p[1] < 90 && p[2] < 90;
      }
    EXPECT_GT(dark, 0) << "no wall drawn at x = " << x;
  }
}
