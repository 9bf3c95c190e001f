// accuracy.png: speed-up (x, log) against relative error (y, log), one series per metric, one
// labelled guide per rung, the allowed errors as dashed lines (render/scatter_plot.h).
#pragma once
#include <string>

#include "app/accuracy/accuracy_report.h"
#include "render/scatter_plot.h"

namespace silo::app {

// The plot of a result.
render::LogLogPlot accuracy_plot(const AccuracyResult& r);
// Writes it as a PNG (1100 x 700 px); false with *error set when it cannot be drawn or written.
bool write_accuracy_png(const std::string& path, const AccuracyResult& r, std::string* error);

}  // namespace silo::app
