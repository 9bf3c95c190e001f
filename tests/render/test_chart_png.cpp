// VTK charts drawn headless (render/chart_png.h): the plots really draw on log axes (VTK 9.1 draws
// none on the first render), points land where their data put them, error bars add ink, and a chart
// with nothing drawable is refused with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "render/chart_png.h"
#include "render/png_io.h"

using namespace silo::render;
namespace fs = std::filesystem;

namespace {

fs::path out_path(const std::string& name) {
  const fs::path d = fs::path(SILO_RENDER_OUTPUT_DIR) / "charts";
  fs::create_directories(d);
  return d / name;
}

// Pixels close to pure red (the series colour below; the chart's own ink is grey or black).
struct RedInk {
  int count = 0;
  double mean_row_left = 0, mean_row_right = 0;  // mean row of the red pixels in each half
  int left = 0, right = 0;
};

RedInk red_ink(const RgbImage& img) {
  RedInk r;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
      if (p[0] < 180 || p[1] > 80 || p[2] > 80) continue;
      ++r.count;
      if (x < img.width / 2) r.mean_row_left += y, ++r.left;
      else r.mean_row_right += y, ++r.right;
    }
  if (r.left) r.mean_row_left /= r.left;
  if (r.right) r.mean_row_right /= r.right;
  return r;
}

ChartSpec two_points(bool with_errors) {
  ChartSpec c;
  c.title = "two points";
  c.x_label = "Gamma";
  c.y_label = "c (m/s)";
  c.log_x = c.log_y = true;
  ChartSeries s;
  s.label = "data";
  s.color = {220, 20, 20};
  s.x = {1e-5, 1e-3};
  s.y = {10.0, 100.0};
  if (with_errors) s.y_err = {5.0, 50.0};
  c.series.push_back(s);
  // A grey reference line so that the axes span more than the points.
  ChartSeries ref;
  ref.color = {120, 120, 120};
  ref.markers = false;
  ref.line = true;
  ref.dashed = true;
  ref.x = {3e-6, 3e-3};
  ref.y = {3.0, 300.0};
  c.series.push_back(ref);
  return c;
}

}  // namespace

TEST(ChartPng, LogAxesDrawThePointsWhereTheDataPutThem) {
  const fs::path p = out_path("two_points.png");
  std::string err;
  ChartSpec spec = two_points(false);
  spec.series[0].label.clear();  // no legend: only the two markers are red
  ASSERT_TRUE(write_chart_png(p.string(), spec, &err)) << err;
  RgbImage img;
  ASSERT_TRUE(read_png(p.string(), &img, &err)) << err;
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 650);
  const RedInk ink = red_ink(img);
  // Two markers of 8 px: tens of red pixels, in both halves.
  ASSERT_GT(ink.left, 20);
  ASSERT_GT(ink.right, 20);
  // y = 100 at x = 1e-3 is drawn higher (a smaller row) than y = 10 at x = 1e-5.
  EXPECT_LT(ink.mean_row_right, ink.mean_row_left - 100);
}

// The legend goes in the corner that hides the fewest points: these rise to the top right, so its red
// swatch is drawn top left, and the top right holds only the marker.
TEST(ChartPng, TheLegendStandsClearOfTheData) {
  const fs::path p = out_path("legend_corner.png");
  std::string err;
  ASSERT_TRUE(write_chart_png(p.string(), two_points(false), &err)) << err;
  RgbImage img;
  ASSERT_TRUE(read_png(p.string(), &img, &err)) << err;
  int top_left = 0;
  for (int y = 0; y < img.height / 4; ++y)
    for (int x = 0; x < img.width / 2; ++x) {
      const std::uint8_t* q = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
      top_left += q[0] >= 180 && q[1] <= 80 && q[2] <= 80;
    }
  EXPECT_GT(top_left, 10);  // the swatch (the lower point, at x = 1e-5, is drawn low)
}

TEST(ChartPng, ErrorBarsAddInk) {
  const fs::path a = out_path("no_bars.png"), b = out_path("bars.png");
  ASSERT_TRUE(write_chart_png(a.string(), two_points(false)));
  ASSERT_TRUE(write_chart_png(b.string(), two_points(true)));
  RgbImage ia, ib;
  ASSERT_TRUE(read_png(a.string(), &ia));
  ASSERT_TRUE(read_png(b.string(), &ib));
  // Bars from y/2 to 1.5 y on a log axis: about 0.48 decade each, ~100 px of 1.5 px wide lines.
  EXPECT_GT(red_ink(ib).count, red_ink(ia).count + 100);
}

TEST(ChartPng, NothingDrawableIsRefused) {
  ChartSpec c;
  c.title = "empty";
  c.log_y = true;
  ChartSeries s;
  s.x = {1.0, 2.0};
  s.y = {0.0, -1.0};  // not on a log axis
  c.series.push_back(s);
  std::string err;
  EXPECT_FALSE(write_chart_png(out_path("empty.png").string(), c, &err));
  EXPECT_NE(err.find("no drawable point"), std::string::npos) << err;
}
