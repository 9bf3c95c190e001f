#include "render/png_io.h"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "render/png_encode.h"

namespace silo::render {
namespace {

void set_error(std::string* e, const std::string& msg) {
  if (e) *e = msg;
}

// Closes fp (the written tmp file) and renames it to path; on any failure removes tmp and says why.
bool close_and_commit(FILE* fp, bool wrote, const std::string& tmp, const std::string& path, std::string* error) {
  if (std::fclose(fp) != 0 || !wrote) {
    std::remove(tmp.c_str());
    set_error(error, "write_png: cannot write " + tmp + " (disk full?)");
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    set_error(error, "write_png: rename to " + path + " failed: " + ec.message());
    return false;
  }
  return true;
}

}  // namespace

bool write_png(const std::string& path, const RgbImage& img, std::string* error, const PngOptions& opt) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() < static_cast<std::size_t>(img.width) * img.height * 3) {
    set_error(error, "write_png: empty or inconsistent image");
    return false;
  }
  const std::string tmp = path + ".tmp";
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) {
    set_error(error, "write_png: cannot open " + tmp);
    return false;
  }
  if (opt.encoder == PngEncoder::frames) {
    std::vector<std::uint8_t> bytes;
    encode_png_rgb(img, &bytes);
    return close_and_commit(fp, std::fwrite(bytes.data(), 1, bytes.size(), fp) == bytes.size(), tmp, path, error);
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    std::remove(tmp.c_str());
    set_error(error, "write_png: libpng error writing " + path);
    return false;
  }
  png_init_io(png, fp);
  png_set_compression_level(png, opt.compression_level);
  // No filter and zlib's default strategy at level 1: on a 720p frame 6.9 ms and 180 kB, against
  // 7.7 ms and 250 kB for the "up" filter with Z_RLE (measured on the default run's frames; the
  // frames' flat runs and repeated rows are LZ77 matches at distance 3 and one row, which the
  // default strategy finds and Z_RLE, distance 1 only, does not).
  png_set_compression_strategy(png, 0);        // Z_DEFAULT_STRATEGY
  png_set_filter(png, 0, PNG_FILTER_NONE);
  png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y) png_write_row(png, const_cast<png_bytep>(img.at(0, y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return close_and_commit(fp, true, tmp, path, error);
}

bool read_png(const std::string& path, RgbImage* img, std::string* error) {
  png_image im{};
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str())) {
    set_error(error, "read_png: " + path + ": " + im.message);
    return false;
  }
  im.format = PNG_FORMAT_RGB;
  img->resize(static_cast<int>(im.width), static_cast<int>(im.height));
  if (!png_image_finish_read(&im, nullptr, img->rgb.data(), 0, nullptr)) {
    set_error(error, "read_png: " + path + ": " + im.message);
    png_image_free(&im);
    return false;
  }
  return true;
}

PngWriter::PngWriter(std::string dir, std::string prefix, PngOptions opt, int first_index)
    : dir_(std::move(dir)), prefix_(std::move(prefix)), opt_(opt), count_(first_index) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
}

std::string PngWriter::write(const RgbImage& img) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", count_);
  const std::string path = (std::filesystem::path(dir_) / (prefix_ + name)).string();
  if (!write_png(path, img, &error_, opt_)) return "";
  ++count_;
  return path;
}

}  // namespace silo::render
