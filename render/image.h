// RgbImage: a packed 8-bit RGB image, rows top to bottom (the order PNG and ffmpeg's rawvideo expect).
#pragma once
#include <cstdint>
#include <vector>

namespace silo::render {

struct RgbImage {
  int width = 0;                    // pixels
  int height = 0;                   // pixels
  std::vector<std::uint8_t> rgb;    // width * height * 3 bytes, row 0 = top

  // Allocates a zeroed image of the given size.
  void resize(int w, int h) {
    width = w;
    height = h;
    rgb.assign(static_cast<std::size_t>(w) * h * 3, 0);
  }
  // Pointer to the pixel at column x, row y (row 0 = top).
  std::uint8_t* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  // Read-only pixel at column x, row y (row 0 = top).
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

}  // namespace silo::render
