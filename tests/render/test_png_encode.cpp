// The frames' own PNG encoder (render/png_encode.h): every image decodes with libpng to the same
// bytes, on noise (literals only), flat and repeated content (long matches at both distances), a
// rendered frame (against libpng's size), a row too wide for the row match, and a single pixel.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

#include "render/demo/synthetic_scene.h"
#include "render/frame_renderer.h"
#include "render/png_encode.h"
#include "render/png_io.h"

using namespace silo::render;
namespace fs = std::filesystem;

namespace {

// Encodes img with the frames' encoder, writes it, and reads it back with libpng.
RgbImage round_trip(const RgbImage& img, std::size_t* bytes = nullptr) {
  std::vector<std::uint8_t> png;
  encode_png_rgb(img, &png);
  if (bytes) *bytes = png.size();
  const fs::path path = fs::temp_directory_path() / ("silo_png_encode_" + std::to_string(img.width) + "x" +
                                                     std::to_string(img.height) + ".png");
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  RgbImage back;
  std::string err;
  EXPECT_TRUE(read_png(path.string(), &back, &err)) << err;
  fs::remove(path);
  return back;
}

}  // namespace

TEST(PngEncode, Adler32MatchesZlibAtEveryLengthAroundItsBlocks) {
  std::vector<std::uint8_t> v(200000);
  std::uint32_t s = 7;
  for (auto& x : v) x = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 23);
  for (std::size_t n : {0ul, 1ul, 31ul, 32ul, 33ul, 65535ul, 65536ul, 65537ul, 65567ul, 200000ul})
    EXPECT_EQ(adler32_lanes(v.data(), n), static_cast<std::uint32_t>(adler32(adler32(0L, Z_NULL, 0), v.data(), static_cast<uInt>(n))))
        << n << " bytes";
  std::vector<std::uint8_t> ff(3000000, 255);  // the largest sums: no overflow before the reduction
  EXPECT_EQ(adler32_lanes(ff.data(), ff.size()),
            static_cast<std::uint32_t>(adler32(adler32(0L, Z_NULL, 0), ff.data(), static_cast<uInt>(ff.size()))));
}

TEST(PngEncode, NoiseDecodesExactly) {
  RgbImage img;
  img.resize(37, 23);
  std::uint32_t s = 12345;
  for (auto& b : img.rgb) b = static_cast<std::uint8_t>((s = s * 1664525u + 1013904223u) >> 24);
  const RgbImage back = round_trip(img);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(PngEncode, FlatAndRepeatedContentDecodesExactlyAndSmall) {
  RgbImage img;
  img.resize(640, 360);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.at(x, y);
      const bool band = (x / 40) % 2 == 0;  // vertical bands: each row repeats the one above
      p[0] = band ? 221 : 59;
      p[1] = band ? 221 : 76;
      p[2] = band ? 221 : 192;
    }
  std::size_t bytes = 0;
  EXPECT_EQ(round_trip(img, &bytes).rgb, img.rgb);
  EXPECT_LT(bytes, 4000u) << "691,200 bytes of pixels in runs";
}

TEST(PngEncode, ARenderedFrameDecodesExactlyAndIsAboutAsSmallAsLibpng) {
  FrameInput in;
  demo::make_synthetic_scene(&in, 3000, 3.0, 0.05);
  RgbImage img;
  FrameRenderer(960, 540).render(in, &img);
  std::size_t bytes = 0;
  EXPECT_EQ(round_trip(img, &bytes).rgb, img.rgb);
  const fs::path ref = fs::temp_directory_path() / "silo_png_encode_libpng.png";
  PngOptions lib;
  lib.encoder = PngEncoder::libpng;
  ASSERT_TRUE(write_png(ref.string(), img, nullptr, lib));
  const std::size_t libpng_bytes = fs::file_size(ref);
  fs::remove(ref);
  EXPECT_LT(static_cast<double>(bytes), 1.5 * static_cast<double>(libpng_bytes)) << bytes << " against libpng's " << libpng_bytes;
}

TEST(PngEncode, RowsTooWideForTheRowMatchAndASinglePixel) {
  RgbImage wide;
  wide.resize(11000, 3);  // a row is 33,001 bytes: beyond deflate's 32 K window
  for (std::size_t i = 0; i < wide.rgb.size(); ++i) wide.rgb[i] = static_cast<std::uint8_t>((i / 300) % 7 * 30);
  EXPECT_EQ(round_trip(wide).rgb, wide.rgb);
  RgbImage one;
  one.resize(1, 1);
  one.rgb = {1, 2, 3};
  EXPECT_EQ(round_trip(one).rgb, one.rgb);
}
