// Colour maps for scalar fields. The default is Moreland's "cool to warm" diverging map
// (K. Moreland, "Diverging Color Maps for Scientific Visualization", ISVC 2009), computed here from
// its published definition: interpolate the two end colours in the Msh space (polar CIELAB) through
// an unsaturated white of magnitude M = 88. It is perceptually ordered on each half and has a neutral
// centre, so the sign of a velocity reads at a glance. The table is built once, in code (no files).
#pragma once
#include <array>
#include <cstdint>

namespace silo::render {

// An 8-bit sRGB colour.
struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

// A 256-entry colour table with a colour for missing data.
class ColorMap {
 public:
  static constexpr int kSize = 256;  // entries in the table

  // Moreland's cool-warm map: blue (59,76,192) -> grey-white (221,221,221) -> red (180,4,38).
  static const ColorMap& cool_warm();

  // Colour of value v on the range [vmin, vmax]; values outside clamp to the ends, NaN gives no_data().
  // Bin rule: index = floor((v - vmin) / (vmax - vmin) * 256), clamped to [0, 255].
  Rgb8 map(double v, double vmin, double vmax) const;
  // Entry i of the table (0 = low end).
  Rgb8 entry(int i) const { return table_[i]; }
  // Colour used for NaN / no data.
  Rgb8 no_data() const { return no_data_; }

  // Interpolates two sRGB colours (components in [0,1]) through Msh space at fraction f in [0,1].
  static std::array<double, 3> msh_interpolate(const std::array<double, 3>& rgb1,
                                               const std::array<double, 3>& rgb2, double f);

 private:
  std::array<Rgb8, kSize> table_{};
  Rgb8 no_data_{200, 200, 200};
};

}  // namespace silo::render
