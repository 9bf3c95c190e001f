// DrawList: "what is drawn" for one frame, independent of any GL context or window.
// A CPU canvas (the particle discs, the spacetime field, the colour bars), plus vector lines and text
// placed in pixel coordinates. The SceneDrawer turns it into VTK actors; nothing here knows VTK.
// Pixel coordinates are continuous, y up, origin at the bottom-left corner of the frame: pixel (i, j)
// covers [i, i+1] x [j, j+1], and row j is row (height - 1 - j) of a top-down RgbImage.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/colormap.h"

namespace silo::render {

// An axis-aligned integer pixel rectangle [x0, x1) x [y0, y1), y up.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
  bool empty() const { return w() <= 0 || h() <= 0; }
};

// A straight line segment in pixel coordinates.
struct LineSeg {
  double x0, y0, x1, y1;  // end points, px (y up)
  Rgb8 color;             // line colour
  int width_px;           // line width in pixels (1 or more)
};

// Horizontal / vertical anchoring of a text item at its position.
enum class HAlign { Left, Center, Right };
enum class VAlign { Bottom, Center, Top };

// A piece of text in pixel coordinates.
struct TextItem {
  std::string text;              // UTF-8
  double x = 0, y = 0;           // anchor, px (y up)
  double size_px = 12;           // font size, px
  HAlign halign = HAlign::Left;  // anchoring
  VAlign valign = VAlign::Bottom;
  double angle_deg = 0;          // counter-clockwise rotation
  Rgb8 color{0, 0, 0};           // text colour
  bool bold = false;             // bold face
  bool background = false;       // draw on a translucent white box (labels over data)
};

// The CPU-rasterised layer: RGB, rows bottom to top (GL order), width * height * 3 bytes.
struct Canvas {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  // Reallocates to w x h filled with colour c.
  void reset(int w, int h, Rgb8 c);
  // Sets pixel (i, j) (j counted from the bottom) to c; no bounds check.
  void set(int i, int j, Rgb8 c) {
    std::uint8_t* p = rgb.data() + (static_cast<std::size_t>(j) * width + i) * 3;
    p[0] = c.r; p[1] = c.g; p[2] = c.b;
  }
  // Pixel (i, j), j from the bottom.
  Rgb8 get(int i, int j) const {
    const std::uint8_t* p = rgb.data() + (static_cast<std::size_t>(j) * width + i) * 3;
    return {p[0], p[1], p[2]};
  }
  // Fills a rectangle (clipped to the canvas) with c.
  void fill(const PixelRect& r, Rgb8 c);
};

// Everything one frame shows.
struct DrawList {
  Canvas canvas;                 // background layer (full frame)
  std::vector<LineSeg> lines;    // drawn over the canvas
  std::vector<TextItem> texts;   // drawn over everything
  // Empties lines and texts (the canvas is reset by the builder).
  void clear_overlays() { lines.clear(); texts.clear(); }
};

// The ink of axes and labels.
inline constexpr Rgb8 kTextInk{20, 20, 20};

// One text item onto the list (the frame builder's labels and the plots' share it).
inline void add_text(DrawList* d, std::string s, double x, double y, double size_px, HAlign h, VAlign v,
                     double angle_deg = 0, Rgb8 color = kTextInk, bool bold = false, bool background = false) {
  TextItem t;
  t.text = std::move(s);
  t.x = x;
  t.y = y;
  t.size_px = size_px;
  t.halign = h;
  t.valign = v;
  t.angle_deg = angle_deg;
  t.color = color;
  t.bold = bold;
  t.background = background;
  d->texts.push_back(std::move(t));
}

}  // namespace silo::render
