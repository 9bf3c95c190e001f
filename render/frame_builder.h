// Frame builders: FrameInput -> DrawList (canvas + lines + text), with no GL involved.
// This is "what is drawn"; SceneDrawer (VTK) and a future GUI decide where it is drawn.
#pragma once
#include <utility>
#include <vector>

#include "render/draw_list.h"
#include "render/frame_input.h"
#include "render/layout.h"

namespace silo::render {

// Where one frame's time went, ms (FrameRenderer::render fills it).
struct FramePhases {
  double discs_ms = 0;    // background and particle discs (raster.h draw_silo)
  double panel_ms = 0;    // spacetime field and colour-bar gradients
  double marks_ms = 0;    // the lists of lines and text (annotations, ticks, labels)
  double lines_ms = 0;    // lines into the canvas (cpu) or the GL render of lines and text (vtk)
  double text_ms = 0;     // text into the canvas (cpu; 0 for vtk, where it is inside lines_ms)
  double image_ms = 0;    // canvas to the top-down image (cpu) or read-back and composite (vtk)
  double total_ms() const { return discs_ms + panel_ms + marks_ms + lines_ms + text_ms + image_ms; }
  // The parts by name ("discs", "panel", "marks", "lines", "text", "image"), ms, for reports.
  std::vector<std::pair<const char*, double>> named() const {
    return {{"discs", discs_ms}, {"panel", panel_ms}, {"marks", marks_ms},
            {"lines", lines_ms}, {"text", text_ms},   {"image", image_ms}};
  }
};

// Builds the movie frame: silo pseudoimage (left), live spacetime panel (right), bars, fronts, labels.
// Reuses out's buffers; returns the layout used (for tests and picking). If phases is given, its
// discs, panel and marks times are set.
Layout build_frame(const FrameInput& in, int width_px, int height_px, DrawList* out, FramePhases* phases = nullptr);

// Builds the whole-run spacetime diagram: field, axes, colour bar, every front's fitted line, labels.
Layout build_spacetime_image(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                             const FrameLabels& labels, int width_px, int height_px, DrawList* out);

// Visible part of front f on the panel: its fitted line from birth to its end time (the current time
// while live, last_time_s when dead) clipped to the axes ranges; false if nothing is visible.
bool front_segment(const FrontMark& f, double time_s, const SpacetimeView& v, double* t0, double* h0,
                   double* t1, double* h1);

}  // namespace silo::render
