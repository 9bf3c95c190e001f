// Layout: where each panel of a frame goes, and how silo / spacetime coordinates map to pixels.
//
// The silo is tall and thin (63 x 700 d): a full-height view at 1080 px gives ~1.5 px per d. The
// default view is therefore the filled part of the column (floor to free surface), and when that is
// still tall the column is cut into k equal strips shown side by side, bottom strip on the left (read
// like columns of text), with k chosen to maximise the pixels per metre. With 30,000 discs of d = 1 m
// (a ~420 m column) at 1920x1080 this gives k = 2 and ~4.6 px per d. A zoom window (e.g. the outlet
// region) goes through the same rule, so a short window is one strip.
#pragma once
#include <vector>

#include "render/draw_list.h"
#include "render/frame_input.h"

namespace silo::render {

// One strip of the silo view: a pixel rectangle showing silo heights [y0_m, y1_m).
struct SiloStrip {
  PixelRect px;       // where it is drawn
  double y0_m = 0;    // lowest height shown
  double y1_m = 0;    // highest height shown
};

// The silo pseudoimage view.
struct SiloView {
  WindowM window;                 // silo window shown (x range shared by all strips)
  double px_per_m = 1;            // scale (same in x and y)
  std::vector<SiloStrip> strips;  // bottom strip first
  // Pixel coordinates (y up) of silo point (x, y); false if y is in no strip.
  bool to_pixel(double x_m, double y_m, double* px, double* py) const;
  // Index of the strip showing height y, or -1.
  int strip_of(double y_m) const;
};

// The spacetime panel: time along x, height along y.
struct SpacetimeView {
  PixelRect px;                   // the field area (axes outside it)
  double t0_s = 0, t1_s = 1;      // time axis range
  double h0_m = 0, h1_m = 1;      // height axis range
  double vmin_m_per_s = -1, vmax_m_per_s = 1;  // colour range in use
  // Pixel x of time t.
  double x_of(double t_s) const { return px.x0 + (t_s - t0_s) / (t1_s - t0_s) * px.w(); }
  // Pixel y (up) of height h.
  double y_of(double h_m) const { return px.y0 + (h_m - h0_m) / (h1_m - h0_m) * px.h(); }
};

// The whole frame.
struct Layout {
  int width_px = 0, height_px = 0;  // frame size
  double font_px = 12;              // base font size
  SiloView silo;                    // pseudoimage (no strips if disabled)
  PixelRect silo_bar;               // its colour bar
  SpacetimeView spacetime;          // spacetime panel (px empty if there is no room)
  PixelRect spacetime_bar;          // its colour bar
};

// Silo window shown when no zoom is given: full width, floor to fill height, a small margin below.
WindowM default_silo_window(const FrameInput& in);
// Colour range of a spacetime field (explicit, or symmetric ±max|v|, 1 m/s if the field is empty).
void spacetime_range(const SpacetimeField& f, double* vmin, double* vmax);
// Frame layout: the silo view on the left, the spacetime panel on the right.
Layout compute_layout(const FrameInput& in, int width_px, int height_px);
// Layout of a spacetime-only image (the whole-run diagram).
Layout compute_spacetime_layout(const SpacetimeField& f, double time_s, int width_px, int height_px);

}  // namespace silo::render
