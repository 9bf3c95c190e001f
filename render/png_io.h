// PNG files. Writing uses the frames' own encoder (png_encode.h) or libpng (zlib level 1, no filter,
// the default strategy: see png_io.cpp for the measurement), and goes to "<path>.tmp" first, then renames, so a reader never sees half a file.
#pragma once
#include <string>

#include "render/image.h"

namespace silo::render {

// Which encoder writes: the frames' own (render/png_encode.h, ~3x faster on frames) or libpng.
enum class PngEncoder { frames, libpng };

// PNG encoding settings.
struct PngOptions {
  PngEncoder encoder = PngEncoder::frames;
  int compression_level = 1;  // libpng's zlib level 0..9 (1 = fast)
};

// Writes img to path atomically (tmp + rename). Returns false and sets *error on failure.
bool write_png(const std::string& path, const RgbImage& img, std::string* error = nullptr,
               const PngOptions& opt = {});
// Reads an 8-bit RGB or RGBA PNG (alpha dropped, palettes/gray expanded). False on failure.
bool read_png(const std::string& path, RgbImage* img, std::string* error = nullptr);

// Writes frames as <dir>/<prefix>NNNNNN.png with a running index.
class PngWriter {
 public:
  // Frames go to dir (created if missing) named prefix + 6-digit index + ".png".
  // The first frame gets index first_index (0, or the frames already there when a run resumes).
  explicit PngWriter(std::string dir, std::string prefix = "frame_", PngOptions opt = {}, int first_index = 0);
  // Writes the next frame; returns its path, or "" on failure (see error()).
  std::string write(const RgbImage& img);
  // The index the next frame gets (frames written so far, plus first_index).
  int count() const { return count_; }
  // Last error message.
  const std::string& error() const { return error_; }

 private:
  std::string dir_, prefix_;
  PngOptions opt_;
  int count_ = 0;
  std::string error_;
};

}  // namespace silo::render
