// A PNG encoder written for the frames (fast, exact, no libpng): the frames are flat runs, repeated
// rows and a few antialiased edges, so the deflate stream is built from two kinds of LZ77 match only,
// at distance 3 (the pixel to the left) and at one row (the pixel above), found greedily, and
// literals, in blocks of 1 MiB of input, each with Huffman codes built from its own symbol counts.
// No filter is used (every row has filter type 0): the row match does what the "up" filter would.
//
// Measured (24 Dec 2026, quiet machine, steady state): 2.9 ms and 179 kB for a 720p frame of the
// default run, against 7.7 ms and 180 kB for libpng at zlib level 1 with no filter (png_io.cpp); a
// 1080p paper frame 5.5 ms against 13.9. Decoded by any PNG reader; tests `PngEncode.*` decode with
// libpng and compare every byte.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/image.h"

namespace silo::render {

// The PNG file (signature, IHDR, one IDAT, IEND) of an RGB image, appended to out.
void encode_png_rgb(const RgbImage& img, std::vector<std::uint8_t>* out);

// Adler-32 of size bytes (zlib's checksum, RFC 1950), computed in 32 lanes so that it vectorises.
std::uint32_t adler32_lanes(const std::uint8_t* data, std::size_t size);

}  // namespace silo::render
