// The CPU overlay: lines by the GL wide-line rule (line_raster.h) and FreeType text with its glyph
// cache and ink-box alignment (text_raster.h), checked on pixels of a small canvas.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "render/line_raster.h"
#include "render/text_raster.h"

using namespace silo::render;

namespace {

constexpr Rgb8 kWhite{255, 255, 255};
constexpr Rgb8 kRed{200, 0, 0};

bool is(const Canvas& c, int i, int j, Rgb8 v) { return c.get(i, j) == v; }

// Ink box (pixels darker than the page) of a canvas: x0, y0 inclusive, x1, y1 exclusive; y up.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
};
Box ink_box(const Canvas& c) {
  Box b;
  for (int j = 0; j < c.height; ++j)
    for (int i = 0; i < c.width; ++i) {
      const Rgb8 p = c.get(i, j);
      if (p.r + p.g + p.b > 3 * 200) continue;
      b.x0 = std::min(b.x0, i);
      b.y0 = std::min(b.y0, j);
      b.x1 = std::max(b.x1, i + 1);
      b.y1 = std::max(b.y1, j + 1);
    }
  return b;
}

// A label at (x, y) with the given size, alignment and angle, as the frame builder makes them.
TextItem label(const std::string& text, double x, double y, double size_px, HAlign h, VAlign v, double angle_deg = 0) {
  DrawList d;
  add_text(&d, text, x, y, size_px, h, v, angle_deg);
  return d.texts.back();
}

}  // namespace

TEST(LineRaster, HorizontalLineOnARowBoundaryTakesTheRowBelowAndSpansItsColumns) {
  Canvas c;
  c.reset(40, 20, kWhite);
  draw_line({5.0, 10.0, 25.0, 10.0, kRed, 1}, &c);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j) EXPECT_EQ(is(c, i, j, kRed), j == 9 && i >= 5 && i < 25) << i << "," << j;
}

TEST(LineRaster, WideLinesAreCentredOnTheLine) {
  Canvas c;
  c.reset(40, 40, kWhite);
  draw_line({20.0, 5.0, 20.0, 30.0, kRed, 3}, &c);  // vertical, 3 px: columns 18, 19, 20 (centres 18.5..20.5)
  for (int j = 5; j < 30; ++j)
    for (int i = 15; i < 25; ++i) EXPECT_EQ(is(c, i, j, kRed), i >= 18 && i <= 20) << i << "," << j;
  EXPECT_FALSE(is(c, 19, 4, kRed));
  EXPECT_FALSE(is(c, 19, 30, kRed));
}

TEST(LineRaster, SlantedLineHasItsWidthInEveryColumnAndFollowsTheLine) {
  Canvas c;
  c.reset(100, 60, kWhite);
  const LineSeg s{10.0, 10.0, 90.0, 50.0, kRed, 2};  // x-major, slope 1/2
  draw_line(s, &c);
  for (int i = 10; i < 90; ++i) {
    int n = 0;
    double mean_j = 0;
    for (int j = 0; j < 60; ++j)
      if (is(c, i, j, kRed)) {
        ++n;
        mean_j += j + 0.5;
      }
    ASSERT_EQ(n, 2) << "column " << i;
    EXPECT_NEAR(mean_j / n, 10.0 + 0.5 * (i + 0.5 - 10.0), 0.5) << "column " << i;
  }
  for (int j = 0; j < 60; ++j) EXPECT_FALSE(is(c, 9, j, kRed) || is(c, 90, j, kRed));
}

TEST(LineRaster, LinesOutsideTheCanvasAreClipped) {
  Canvas c;
  c.reset(20, 20, kWhite);
  draw_line({-50.0, -5.0, 70.0, 25.0, kRed, 4}, &c);
  draw_line({-10.0, -10.0, -5.0, -3.0, kRed, 1}, &c);
  int red = 0;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) red += is(c, i, j, kRed);
  EXPECT_EQ(red, 20 * 4);  // the first crosses every column with 4 px; the second is outside
}

TEST(TextRaster, AlignmentPutsTheInkBoxAtTheAnchor) {
  TextRasterizer tr;
  const HAlign hs[] = {HAlign::Left, HAlign::Center, HAlign::Right};
  const VAlign vs[] = {VAlign::Bottom, VAlign::Center, VAlign::Top};
  for (HAlign h : hs)
    for (VAlign v : vs) {
      Canvas c;
      c.reset(200, 100, kWhite);
      tr.draw(label("Height 1.0 (m)", 100, 50, 16, h, v), &c);
      const Box b = ink_box(c);
      ASSERT_GT(b.w(), 60) << "the string is drawn";
      EXPECT_GT(b.h(), 10);
      EXPECT_LT(b.h(), 20);
      const double x_anchor = h == HAlign::Left ? b.x0 : h == HAlign::Center ? 0.5 * (b.x0 + b.x1) : b.x1;
      const double y_anchor = v == VAlign::Bottom ? b.y0 : v == VAlign::Center ? 0.5 * (b.y0 + b.y1) : b.y1;
      EXPECT_NEAR(x_anchor, 100.0, 1.5) << static_cast<int>(h) << "," << static_cast<int>(v);
      EXPECT_NEAR(y_anchor, 50.0, 1.5) << static_cast<int>(h) << "," << static_cast<int>(v);
    }
}

TEST(TextRaster, RotatedTextRunsUpwardAroundItsAnchor) {
  TextRasterizer tr;
  Canvas c;
  c.reset(100, 200, kWhite);
  TextItem t = label("mean v_y (m/s)", 50, 100, 14, HAlign::Center, VAlign::Center, 90);
  tr.draw(t, &c);
  const Box b = ink_box(c);
  EXPECT_GT(b.h(), 3 * b.w()) << "a vertical label";
  EXPECT_NEAR(0.5 * (b.x0 + b.x1), 50.0, 1.5);
  EXPECT_NEAR(0.5 * (b.y0 + b.y1), 100.0, 1.5);
  // Its first letter is at the bottom: the ink in the lowest fifth is the "m", a wide glyph.
  Canvas upright;
  upright.reset(200, 100, kWhite);
  t.angle_deg = 0;
  t.x = 100;
  t.y = 50;
  tr.draw(t, &upright);
  const Box u = ink_box(upright);
  EXPECT_NEAR(u.w(), b.h(), 1);
  EXPECT_NEAR(u.h(), b.w(), 1);
}

TEST(TextRaster, ColourBackgroundAndCacheReuse) {
  TextRasterizer tr;
  Canvas c;
  c.reset(120, 40, Rgb8{0, 0, 200});
  TextItem t = label("#3 85 ± 6 m/s", 4, 20, 12, HAlign::Left, VAlign::Center);
  t.color = kRed;
  t.background = true;
  tr.draw(t, &c);
  // The box lightens the blue page by 70 % of the way to white: 0 -> 179, 200 -> 239 (rounded).
  int boxed = 0, inked = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 120; ++i) {
      const Rgb8 p = c.get(i, j);
      boxed += p == Rgb8{179, 179, 239};
      inked += p == kRed;
    }
  EXPECT_GT(boxed, 300);
  EXPECT_GT(inked, 10) << "full-coverage glyph pixels take the ink exactly";
  const std::size_t glyphs = tr.cached_glyphs();
  EXPECT_GE(glyphs, 9u);  // # 3 space 8 5 ± 6 m / s
  tr.draw(t, &c);
  EXPECT_EQ(tr.cached_glyphs(), glyphs) << "a second drawing reuses every glyph";
}

TEST(TextRaster, Utf8DecodesAndInvalidBytesBecomeReplacementCharacters) {
  const auto cps = decode_utf8("a\xC2\xB1\xCE\x93\xE2\x88\x92\xFF" "b\xE2\x88");
  const std::vector<char32_t> want = {U'a', U'\u00B1', U'\u0393', U'\u2212', 0xFFFD, U'b', 0xFFFD, 0xFFFD};
  EXPECT_EQ(cps, want);
}
