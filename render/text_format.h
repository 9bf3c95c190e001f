// Number formatting for labels: fixed decimals, pretty scientific (1.00×10⁵), value ± error.
#pragma once
#include <string>

namespace silo::render {

// v with a fixed number of decimals ("-" for NaN).
std::string format_fixed(double v, int decimals);
// v as "m.mm×10ᵉ" with `decimals` digits in the mantissa; plain fixed when 0.01 <= |v| < 1000.
std::string format_pretty(double v, int decimals);
// "v ± err unit" with decimals set by the error (two significant digits when err < 1 unit of the
// last kept digit); "unresolved" when v is NaN; "v unit" when err is NaN.
std::string format_value_error(double v, double err, const std::string& unit);
// Tick step near range / target_count from the sequence 1, 2, 5 x 10^k.
double nice_step(double range, double target_count);
// Decimals needed to print multiples of step.
int step_decimals(double step);

}  // namespace silo::render
