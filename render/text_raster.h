// Text drawn straight into the CPU canvas through FreeType, with a glyph cache: each (face, size,
// character) is rendered once to an 8-bit coverage bitmap and blended into every later frame, so a
// frame's ~100 labels cost a few hundred small blits, not a texture upload per label.
//
// Placement (TextItem's anchor and alignment) uses the string's ink box, as VTK's text actors did (so
// the frames kept their look): Bottom puts the lowest inked row at the anchor, Top the highest,
// Center their midpoint; Left, Center and Right the same across. Angles are multiples of 90 degrees
// (the frames use 0 and 90; others are rounded to the nearest).
// Colour: out = bg + (ink - bg) * coverage / 255 in 8-bit sRGB values. The optional background is a
// white box at 70 % opacity around the line box, padded by 0.15 of the font size.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/draw_list.h"

namespace silo::render {

class TextRasterizer {
 public:
  // Loads the fonts; throws std::runtime_error naming the package if no font file is found.
  TextRasterizer();
  ~TextRasterizer();
  TextRasterizer(const TextRasterizer&) = delete;
  TextRasterizer& operator=(const TextRasterizer&) = delete;

  // Draws one item into the canvas (clipped to it).
  void draw(const TextItem& t, Canvas* canvas);
  // Draws every item, in order.
  void draw(const std::vector<TextItem>& items, Canvas* canvas);
  // Glyphs rendered so far (the cache's size; a test checks that frames reuse them).
  std::size_t cached_glyphs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Decodes UTF-8 into code points (an invalid byte becomes U+FFFD).
std::vector<char32_t> decode_utf8(const std::string& s);

}  // namespace silo::render
