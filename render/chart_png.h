// XY charts drawn headless with VTK's chart module (vtkChartXY in an OffscreenContext) and written as
// PNG: the sweep's figures (app/sweep/sweep_figures.h). Each series is markers, a line, or both, with
// optional vertical error bars; axes may be logarithmic; a legend names the series that have a label.
//
// VTK 9.1 lessons (docs/render.md): the chart draws in the same OSMesa-backed window as the frames
// (a vtkContextActor in the context's renderer); with log axes the first render lays out the axes
// but draws no plot, so the window is rendered twice; error bars are one vtkPlotLine per series
// whose segments are separated by NaN points (the plot breaks its line at "bad" points).
#pragma once
#include <string>
#include <vector>

#include "render/colormap.h"

namespace silo::render {

// One series of a chart.
struct ChartSeries {
  std::string label;                 // legend text ("" = not in the legend)
  Rgb8 color;
  std::vector<double> x, y;          // data (non-finite and, on a log axis, non-positive points are skipped)
  std::vector<double> y_err;         // vertical error bars (empty = none; per point, ≤ 0 or NaN = none)
  bool markers = true;               // draw the points
  bool line = false;                 // join them in order
  bool dashed = false;               // the line dashed (reference laws)
  float line_width = 2.0f;
  float marker_size = 8.0f;
};

// A whole chart.
struct ChartSpec {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<ChartSeries> series;
  int width_px = 900, height_px = 650;
};

// Draws the chart and writes it to path (PNG, atomically). False and *error on failure (no OSMesa,
// nothing drawable, the file not writable).
bool write_chart_png(const std::string& path, const ChartSpec& chart, std::string* error = nullptr);

}  // namespace silo::render
