// CPU rasteriser: a disc covers the pixels whose centres are within its radius, in the map's colour.
#include <gtest/gtest.h>

#include <cmath>

#include "render/colormap.h"
#include "render/frame_builder.h"
#include "render/raster.h"

using namespace silo::render;

namespace {

FrameInput one_particle(double x, double y, double r, double vy) {
  FrameInput in;
  in.width_m = 20.0;
  in.height_m = 40.0;
  in.outlet_width_m = 4.0;
  in.zoom = WindowM{0.0, 0.0, 20.0, 20.0};
  in.x_m = {x};
  in.y_m = {y};
  in.radius_m = {r};
  in.vy_m_per_s = {vy};
  return in;
}

}  // namespace

TEST(Raster, DiscAreaAndColour) {
  const FrameInput in = one_particle(10.0, 10.0, 2.0, -1.0);
  DrawList d;
  const Layout L = build_frame(in, 640, 360, &d);
  const Rgb8 c = ColorMap::cool_warm().map(-1.0, -2.0, 2.0);
  int count = 0;
  for (int j = 0; j < d.canvas.height; ++j)
    for (int i = 0; i < d.canvas.width; ++i) count += d.canvas.get(i, j) == c ? 1 : 0;
  // Covered pixels ~ π r_px^2 (pixel-centre sampling; the error is of order the perimeter, 2π r_px).
  const double r_px = 2.0 * L.silo.px_per_m;
  EXPECT_NEAR(count, M_PI * r_px * r_px, 2 * M_PI * r_px);
  double px, py;
  ASSERT_TRUE(L.silo.to_pixel(10.0, 10.0, &px, &py));
  EXPECT_EQ(d.canvas.get(static_cast<int>(px), static_cast<int>(py)), c);
  // A pixel just outside the radius keeps the silo interior colour.
  EXPECT_EQ(d.canvas.get(static_cast<int>(px + r_px + 2), static_cast<int>(py)), kSiloInteriorColor);
}

TEST(Raster, SubPixelDiscStillMarksItsCentre) {
  const FrameInput in = one_particle(5.0, 5.0, 0.01, 1.5);
  DrawList d;
  const Layout L = build_frame(in, 320, 180, &d);
  double px, py;
  ASSERT_TRUE(L.silo.to_pixel(5.0, 5.0, &px, &py));
  EXPECT_EQ(d.canvas.get(static_cast<int>(px), static_cast<int>(py)), ColorMap::cool_warm().map(1.5, -2, 2));
}

TEST(Raster, FieldUsesNearestSampleAndNoDataBeyond) {
  // Two samples (t = 0, 1) of two bins; the time axis runs to 4 s, so t > 1.5 s has no data.
  FrameInput in;
  in.time_s = 4.0;
  in.spacetime.times_s = {0.0, 1.0};
  in.spacetime.heights_m = {1.0, 3.0};
  in.spacetime.vy_m_per_s = {-1.0f, 1.0f, 0.5f, -0.5f};  // row t=0: (-1, 1); row t=1: (0.5, -0.5)
  in.spacetime.vmin_m_per_s = -1.0;
  in.spacetime.vmax_m_per_s = 1.0;
  DrawList d;
  const Layout L = build_frame(in, 800, 450, &d);
  const SpacetimeView& v = L.spacetime;
  const ColorMap& m = ColorMap::cool_warm();
  auto at = [&](double t, double h) { return d.canvas.get(static_cast<int>(v.x_of(t)), static_cast<int>(v.y_of(h))); };
  EXPECT_EQ(at(0.2, 1.0), m.map(-1.0, -1, 1));
  EXPECT_EQ(at(0.2, 3.0), m.map(1.0, -1, 1));
  EXPECT_EQ(at(0.9, 1.0), m.map(0.5, -1, 1));
  EXPECT_EQ(at(1.2, 3.0), m.map(-0.5, -1, 1));
  EXPECT_EQ(at(3.0, 1.0), m.no_data());
}
