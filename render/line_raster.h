// Lines drawn straight into the CPU canvas, with the rule a GL context uses for wide lines without
// antialiasing (the rule the frames were drawn with when VTK drew their lines): an x-major segment
// (|dx| >= |dy|) covers, in each pixel column whose centre lies between its end points, the w pixels
// nearest to the line's height there; a y-major one the same with rows and columns swapped. No caps,
// no blending: each covered pixel takes the line's colour.
#pragma once
#include <vector>

#include "render/draw_list.h"

namespace silo::render {

// Draws one segment into the canvas (clipped to it).
void draw_line(const LineSeg& s, Canvas* canvas);

// Draws every segment, in order.
void draw_lines(const std::vector<LineSeg>& segs, Canvas* canvas);

}  // namespace silo::render
