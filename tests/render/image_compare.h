// f3d-style image comparison against a baseline PNG under tests/render/baselines/.
// - missing baseline: the output is written to the build dir and the comparison fails;
// - mismatch: output and a diff image are written next to it, and error vs threshold is reported;
// - SILO_UPDATE_BASELINES=1 in the environment writes the output as the new baseline (and passes).
// Error = share of pixels whose largest channel difference exceeds kPixelTolerance (0..1).
#pragma once
#include <string>

#include "render/image.h"

namespace silo::render::test {

inline constexpr int kPixelTolerance = 12;  // per-channel difference still counted as equal

struct CompareResult {
  bool pass = false;      // error <= threshold (or baseline updated)
  double error = 1.0;     // share of differing pixels
  std::string message;    // human-readable outcome (paths, error vs threshold)
};

// Compares img with baselines/<name>.png at the given threshold (share of differing pixels).
CompareResult compare_with_baseline(const RgbImage& img, const std::string& name, double threshold);

}  // namespace silo::render::test
