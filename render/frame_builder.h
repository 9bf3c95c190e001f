// Frame builders: FrameInput -> DrawList (canvas + lines + text), with no GL involved.
// This is "what is drawn"; SceneDrawer (VTK) and a future GUI decide where it is drawn.
#pragma once
#include <vector>

#include "render/draw_list.h"
#include "render/frame_input.h"
#include "render/layout.h"

namespace silo::render {

// Builds the movie frame: silo pseudoimage (left), live spacetime panel (right), bars, fronts, labels.
// Reuses out's buffers; returns the layout used (for tests and picking).
Layout build_frame(const FrameInput& in, int width_px, int height_px, DrawList* out);

// Builds the whole-run spacetime diagram: field, axes, colour bar, every front's fitted line, labels.
Layout build_spacetime_image(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                             const FrameLabels& labels, int width_px, int height_px, DrawList* out);

// Visible part of front f on the panel: its fitted line from birth to its end time (the current time
// while live, last_time_s when dead) clipped to the axes ranges; false if nothing is visible.
bool front_segment(const FrontMark& f, double time_s, const SpacetimeView& v, double* t0, double* h0,
                   double* t1, double* h1);

}  // namespace silo::render
