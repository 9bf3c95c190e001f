#include "image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "render/png_io.h"

namespace silo::render::test {

CompareResult compare_with_baseline(const RgbImage& img, const std::string& name, double threshold) {
  namespace fs = std::filesystem;
  CompareResult r;
  const fs::path baseline = fs::path(SILO_RENDER_BASELINE_DIR) / (name + ".png");
  const fs::path out_dir = SILO_RENDER_OUTPUT_DIR;
  fs::create_directories(out_dir);
  const fs::path output = out_dir / (name + ".png");
  const fs::path diff_path = out_dir / (name + ".diff.png");
  write_png(output.string(), img);
  const char* update = std::getenv("SILO_UPDATE_BASELINES");
  if (update && std::string(update) == "1") {
    fs::create_directories(baseline.parent_path());
    r.pass = write_png(baseline.string(), img);
    r.error = 0;
    r.message = "baseline updated: " + baseline.string();
    return r;
  }
  RgbImage base;
  if (!fs::exists(baseline) || !read_png(baseline.string(), &base)) {
    r.message = "missing baseline " + baseline.string() + "; output written to " + output.string() +
                " (copy it there, or rerun with SILO_UPDATE_BASELINES=1)";
    return r;
  }
  if (base.width != img.width || base.height != img.height) {
    r.message = "size mismatch: baseline " + std::to_string(base.width) + "x" + std::to_string(base.height) +
                ", output " + std::to_string(img.width) + "x" + std::to_string(img.height) + " (" + output.string() + ")";
    return r;
  }
  RgbImage diff;
  diff.resize(img.width, img.height);
  long bad = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* a = img.at(x, y);
      const std::uint8_t* b = base.at(x, y);
      const int d = std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
      std::uint8_t* o = diff.at(x, y);
      const std::uint8_t grey = static_cast<std::uint8_t>((b[0] + b[1] + b[2]) / 12 + 170);  // faded baseline
      if (d > kPixelTolerance) {
        ++bad;
        o[0] = 255;
        o[1] = 0;
        o[2] = 0;
      } else {
        o[0] = o[1] = o[2] = grey;
      }
    }
  r.error = static_cast<double>(bad) / (static_cast<double>(img.width) * img.height);
  r.pass = r.error <= threshold;
  std::ostringstream m;
  m << name << ": error " << r.error << " vs threshold " << threshold << " (" << bad << " pixels differ by more than "
    << kPixelTolerance << ")";
  if (r.pass) {
    std::error_code ec;
    fs::remove(diff_path, ec);  // no stale diff from an earlier failure
  } else {
    write_png(diff_path.string(), diff);
    m << "; output " << output.string() << ", diff " << diff_path.string();
  }
  r.message = m.str();
  return r;
}

}  // namespace silo::render::test
