// Moreland cool-warm map: end points and centre from the published definition, ordering, binning.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "render/colormap.h"

using silo::render::ColorMap;
using silo::render::Rgb8;

namespace {

// Relative luminance Y of an sRGB colour (linearise, then 0.2126 R + 0.7152 G + 0.0722 B).
double luminance(Rgb8 c) {
  auto lin = [](int v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

void expect_near(Rgb8 c, int r, int g, int b, int tol) {
  EXPECT_NEAR(c.r, r, tol);
  EXPECT_NEAR(c.g, g, tol);
  EXPECT_NEAR(c.b, b, tol);
}

}  // namespace

TEST(ColorMap, EndsAreMorelandsControlColours) {
  // Moreland (2009) defines the map by its ends, RGB (59, 76, 192) and (180, 4, 38): interpolation at
  // f = 0 and f = 1 must return them (round trip sRGB -> Msh -> sRGB), to within rounding.
  const ColorMap& m = ColorMap::cool_warm();
  expect_near(m.entry(0), 59, 76, 192, 1);
  expect_near(m.entry(ColorMap::kSize - 1), 180, 4, 38, 1);
}

TEST(ColorMap, CentreIsNeutralGrey) {
  // The centre is the unsaturated white of magnitude M = 88 (L* = 88): Moreland's table gives
  // (0.865, 0.865, 0.865) = (221, 221, 221).
  const auto c = ColorMap::msh_interpolate({59 / 255.0, 76 / 255.0, 192 / 255.0}, {180 / 255.0, 4 / 255.0, 38 / 255.0}, 0.5);
  EXPECT_NEAR(c[0] * 255, 221, 1.5);
  EXPECT_NEAR(c[1] * 255, 221, 1.5);
  EXPECT_NEAR(c[2] * 255, 221, 1.5);
}

TEST(ColorMap, LuminanceRisesToTheCentreThenFalls) {
  // Msh interpolation runs L* = M cos s monotonically towards the white centre on each half. Checked on
  // the unrounded colours (8-bit rounding of the table adds ~0.2 % zig-zag in Y between neighbours).
  const std::array<double, 3> cool = {59 / 255.0, 76 / 255.0, 192 / 255.0}, warm = {180 / 255.0, 4 / 255.0, 38 / 255.0};
  auto y_at = [&](double f) {
    const auto c = ColorMap::msh_interpolate(cool, warm, f);
    auto lin = [](double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); };
    return 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
  };
  for (int i = 1; i <= 100; ++i) EXPECT_GT(y_at(0.005 * i), y_at(0.005 * (i - 1))) << i;
  for (int i = 101; i <= 200; ++i) EXPECT_LT(y_at(0.005 * i), y_at(0.005 * (i - 1))) << i;
  // The 8-bit table follows the same trend within rounding.
  const ColorMap& m = ColorMap::cool_warm();
  for (int i = 1; i < ColorMap::kSize / 2; ++i) EXPECT_GE(luminance(m.entry(i)), luminance(m.entry(i - 1)) - 3e-3) << i;
  for (int i = ColorMap::kSize / 2 + 1; i < ColorMap::kSize; ++i)
    EXPECT_LE(luminance(m.entry(i)), luminance(m.entry(i - 1)) + 3e-3) << i;
}

TEST(ColorMap, BinningClampsAndMarksMissingData) {
  const ColorMap& m = ColorMap::cool_warm();
  // index = floor((v - vmin) / (vmax - vmin) * 256): v = 0 on [-2, 2] -> 128; v = -2 -> 0; v = 1.99 -> 255.
  EXPECT_EQ(m.map(0.0, -2, 2), m.entry(128));
  EXPECT_EQ(m.map(-2.0, -2, 2), m.entry(0));
  EXPECT_EQ(m.map(1.99, -2, 2), m.entry(255));
  EXPECT_EQ(m.map(-50.0, -2, 2), m.entry(0));   // clamped
  EXPECT_EQ(m.map(50.0, -2, 2), m.entry(255));  // clamped
  EXPECT_EQ(m.map(std::nan(""), -2, 2), m.no_data());
}
