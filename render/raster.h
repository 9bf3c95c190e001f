// CPU rasterisation of the dense layers: particle discs, the spacetime field, colour-bar gradients.
// Exact and deterministic: a pixel is inside a disc when its centre is within the radius, and a
// disc always covers at least the pixel holding its centre; later particles paint over earlier ones.
#pragma once
#include "render/colormap.h"
#include "render/draw_list.h"
#include "render/frame_input.h"
#include "render/layout.h"

namespace silo::render {

// Page (outside panels), silo interior and outside-the-silo colours.
inline constexpr Rgb8 kPageColor{255, 255, 255};
inline constexpr Rgb8 kSiloInteriorColor{40, 40, 44};
inline constexpr Rgb8 kOutsideSiloColor{150, 150, 150};

// Paints the silo strips: interior / exterior background, then every particle as a disc coloured by vy.
void draw_silo(const FrameInput& in, const SiloView& view, const ColorMap& cmap, Canvas* canvas);
// Paints the spacetime field into view.px (nearest sample in time and height; no data = cmap.no_data()).
void draw_field(const SpacetimeField& f, const SpacetimeView& view, const ColorMap& cmap, Canvas* canvas);
// Paints a vertical colour-bar gradient (low end at the bottom).
void draw_bar_gradient(const PixelRect& r, const ColorMap& cmap, Canvas* canvas);

}  // namespace silo::render
