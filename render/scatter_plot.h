// A log–log scatter plot (used by `silo accuracy`: speed-up against relative error). Markers per
// series (one colour and shape each), an optional horizontal bound line per series, labelled
// vertical guides (one per x of interest, e.g. a rung), a legend and decade grid lines.
// build_log_log_plot() is CPU only (a DrawList); write_log_log_png() draws it headless (OSMesa).
// Points with y <= 0 (an error of exactly 0) sit on the bottom axis, a decade below the smallest positive
// value; non-finite points are skipped.
#pragma once
#include <string>
#include <vector>

#include "render/draw_list.h"

namespace silo::render {

enum class MarkerShape { Circle, Square, Diamond, Triangle, Cross };

struct PlotPoint {
  double x = 0, y = 0;                 // data coordinates (x > 0; y > 0, or <= 0 for "zero")
};

struct PlotSeries {
  std::string label;                   // legend text
  Rgb8 color;                          // marker and bound colour
  MarkerShape shape = MarkerShape::Circle;
  std::vector<PlotPoint> points;
  double bound_y = 0;                  // a horizontal dashed line at this y when > 0 (e.g. the allowed error)
  std::string bound_label;             // its label at the right end
};

struct PlotGuide {
  double x = 0;                        // data x of a thin vertical line
  std::string label;                   // text above the plot area
};

struct LogLogPlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotGuide> guides;
  std::string note;                    // a line under the plot (e.g. how zeros are drawn)
  bool y_as_percent = true;            // y tick labels 0.1%, 1%, 10% (else 10^k)
};

// The plot area in pixels and its log10 ranges (for tests).
struct LogLogFrame {
  PixelRect area;                      // y up
  double log_x0 = 0, log_x1 = 1, log_y0 = 0, log_y1 = 1;
  double px_x(double x) const;         // pixel x of a data x
  double px_y(double y) const;         // pixel y of a data y (y <= 0: the bottom edge)
};

// Builds the plot into d (canvas reset to width x height); returns the frame used.
LogLogFrame build_log_log_plot(const LogLogPlot& p, int width_px, int height_px, DrawList* d);
// Renders the plot headless and writes a PNG; false with *error set on failure (no OSMesa, unwritable path).
bool write_log_log_png(const std::string& path, const LogLogPlot& p, int width_px, int height_px, std::string* error = nullptr);

}  // namespace silo::render
