// Moreland's diverging colour map from its definition (ISVC 2009, section 4 and its appendix):
//   sRGB -> linear RGB -> CIE XYZ (D65) -> CIELAB -> Msh (M = |Lab|, s = acos(L/M), h = atan2(b, a)),
//   linear interpolation in Msh with a white midpoint M_mid = max(M1, M2, 88) and an adjusted hue
//   where one end is unsaturated, then back to sRGB.
#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace silo::render {
namespace {

using Vec3 = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;
// Reference white used by Moreland (D65).
constexpr Vec3 kWhite = {0.9505, 1.0, 1.089};

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double linear_to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

// CIELAB companding f(t) and its inverse.
double lab_f(double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; }
double lab_finv(double t) { return t > 0.20689 ? t * t * t : (t - 16.0 / 116.0) / 7.787; }

Vec3 rgb_to_msh(const Vec3& srgb) {
  const double r = srgb_to_linear(srgb[0]), g = srgb_to_linear(srgb[1]), b = srgb_to_linear(srgb[2]);
  const double x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
  const double fx = lab_f(x / kWhite[0]), fy = lab_f(y / kWhite[1]), fz = lab_f(z / kWhite[2]);
  const double L = 116.0 * fy - 16.0, A = 500.0 * (fx - fy), B = 200.0 * (fy - fz);
  const double m = std::sqrt(L * L + A * A + B * B);
  const double s = m > 0.001 ? std::acos(L / m) : 0.0;
  const double h = s > 0.001 ? std::atan2(B, A) : 0.0;
  return {m, s, h};
}

Vec3 msh_to_rgb(const Vec3& msh) {
  const double L = msh[0] * std::cos(msh[1]);
  const double A = msh[0] * std::sin(msh[1]) * std::cos(msh[2]);
  const double B = msh[0] * std::sin(msh[1]) * std::sin(msh[2]);
  const double fy = (L + 16.0) / 116.0, fx = fy + A / 500.0, fz = fy - B / 200.0;
  const double x = kWhite[0] * lab_finv(fx), y = kWhite[1] * lab_finv(fy), z = kWhite[2] * lab_finv(fz);
  const double r = 3.2406 * x - 1.5372 * y - 0.4986 * z;
  const double g = -0.9689 * x + 1.8758 * y + 0.0415 * z;
  const double b = 0.0557 * x - 0.2040 * y + 1.0570 * z;
  return {std::clamp(linear_to_srgb(r), 0.0, 1.0), std::clamp(linear_to_srgb(g), 0.0, 1.0),
          std::clamp(linear_to_srgb(b), 0.0, 1.0)};
}

// Hue for an unsaturated end so the interpolation does not spin through unrelated hues:
//   h' = h ± s * sqrt(M_unsat^2 - M^2) / (M * sin s).
double adjust_hue(const Vec3& msh, double m_unsat) {
  if (msh[0] >= m_unsat) return msh[2];
  const double spin = msh[1] * std::sqrt(m_unsat * m_unsat - msh[0] * msh[0]) / (msh[0] * std::sin(msh[1]));
  return msh[2] > -kPi / 3.0 ? msh[2] + spin : msh[2] - spin;
}

std::uint8_t to_byte(double c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

}  // namespace

Vec3 ColorMap::msh_interpolate(const Vec3& rgb1, const Vec3& rgb2, double f) {
  Vec3 a = rgb_to_msh(rgb1), b = rgb_to_msh(rgb2);
  // Two saturated, distinct hues: pass through white at the centre.
  if (a[1] > 0.05 && b[1] > 0.05 && std::abs(a[2] - b[2]) > kPi / 3.0) {
    const double m_mid = std::max({a[0], b[0], 88.0});
    if (f < 0.5) {
      b = {m_mid, 0.0, 0.0};
      f = 2.0 * f;
    } else {
      a = {m_mid, 0.0, 0.0};
      f = 2.0 * f - 1.0;
    }
  }
  if (a[1] < 0.05 && b[1] > 0.05) a[2] = adjust_hue(b, a[0]);
  else if (b[1] < 0.05 && a[1] > 0.05) b[2] = adjust_hue(a, b[0]);
  const Vec3 mid = {(1 - f) * a[0] + f * b[0], (1 - f) * a[1] + f * b[1], (1 - f) * a[2] + f * b[2]};
  return msh_to_rgb(mid);
}

const ColorMap& ColorMap::cool_warm() {
  static const ColorMap map = [] {
    ColorMap m;
    const Vec3 cool = {59.0 / 255.0, 76.0 / 255.0, 192.0 / 255.0};
    const Vec3 warm = {180.0 / 255.0, 4.0 / 255.0, 38.0 / 255.0};
    for (int i = 0; i < kSize; ++i) {
      const Vec3 c = msh_interpolate(cool, warm, static_cast<double>(i) / (kSize - 1));
      m.table_[i] = {to_byte(c[0]), to_byte(c[1]), to_byte(c[2])};
    }
    m.no_data_ = {236, 226, 198};  // a pale sand, not a grey: the map's own middle (zero) is a light grey
    return m;
  }();
  return map;
}

Rgb8 ColorMap::map(double v, double vmin, double vmax) const {
  if (std::isnan(v)) return no_data_;
  const double span = vmax - vmin;
  // Same arithmetic as the inlined loop in raster.cpp's draw_field: floor((v - vmin) * (256 / span)).
  const double u = span > 0 ? std::floor((v - vmin) * (kSize / span)) : kSize / 2;
  return table_[u <= 0 ? 0 : (u >= kSize - 1 ? kSize - 1 : static_cast<int>(u))];
}

}  // namespace silo::render
