#include "render/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace silo::render {

std::string format_fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 9), v == 0 ? 0.0 : v);  // no "-0"
  return buf;
}

std::string format_pretty(double v, int decimals) {
  if (std::isnan(v)) return "-";
  const double a = std::abs(v);
  if (a == 0 || (a >= 0.01 && a < 1000)) return format_fixed(v, decimals);
  int e = static_cast<int>(std::floor(std::log10(a)));
  double m = v / std::pow(10.0, e);
  if (std::abs(std::stod(format_fixed(m, decimals))) >= 10) {  // rounding 9.999 -> 10.0
    m /= 10;
    ++e;
  }
  static const char* kSup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string exp = e < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(e))) exp += kSup[c - '0'];
  return format_fixed(m, decimals) + "×10" + exp;
}

std::string format_value_error(double v, double err, const std::string& unit) {
  if (std::isnan(v)) return "unresolved";
  const std::string u = unit.empty() ? "" : " " + unit;
  if (!(err > 0) || std::isinf(err)) {
    const int d = std::abs(v) >= 100 ? 0 : (std::abs(v) >= 10 ? 1 : 2);
    return format_fixed(v, d) + u;
  }
  // Two significant digits of the error: decimals = 1 - floor(log10(err)), at least 0.
  const int d = std::clamp(1 - static_cast<int>(std::floor(std::log10(err))), 0, 6);
  return format_fixed(v, d) + " ± " + format_fixed(err, d) + u;
}

double nice_step(double range, double target_count) {
  if (!(range > 0) || !(target_count > 0)) return 1.0;
  const double raw = range / target_count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double n = raw / mag;
  const double m = n < 1.5 ? 1 : (n < 3 ? 2 : (n < 7 ? 5 : 10));
  return m * mag;
}

int step_decimals(double step) {
  if (!(step > 0)) return 0;
  return std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
}

}  // namespace silo::render
