// Label formatting: value ± error with decimals from the error, "unresolved", pretty powers of ten, ticks.
#include <gtest/gtest.h>

#include <cmath>

#include "render/text_format.h"

using namespace silo::render;

TEST(TextFormat, ValueWithErrorKeepsTwoSignificantDigitsOfTheError) {
  // err = 0.42 -> decimals = 1 - floor(log10 0.42) = 2.
  EXPECT_EQ(format_value_error(12.3, 0.42, "m/s"), "12.30 ± 0.42 m/s");
  // err = 3.1 -> decimals = 1 - 0 = 1.
  EXPECT_EQ(format_value_error(120.0, 3.1, "m/s"), "120.0 ± 3.1 m/s");
}

TEST(TextFormat, NanIsUnresolved) {
  EXPECT_EQ(format_value_error(std::nan(""), 0.1, "Hz"), "unresolved");
  EXPECT_EQ(format_value_error(1.5, std::nan(""), "Hz"), "1.50 Hz");
}

TEST(TextFormat, PrettyPowersOfTen) {
  EXPECT_EQ(format_pretty(1e5, 2), "1.00×10⁵");
  EXPECT_EQ(format_pretty(2.5e-4, 1), "2.5×10⁻⁴");
  EXPECT_EQ(format_pretty(9.999e6, 2), "1.00×10⁷");  // mantissa rounding carries into the exponent
  EXPECT_EQ(format_pretty(12.5, 1), "12.5");
}

TEST(TextFormat, NiceSteps) {
  EXPECT_DOUBLE_EQ(nice_step(10, 5), 2);      // raw 2 -> 2
  EXPECT_DOUBLE_EQ(nice_step(4, 8), 0.5);     // raw 0.5 -> 5 x 0.1
  EXPECT_DOUBLE_EQ(nice_step(700, 7), 100);   // raw 100 -> 1 x 100
  EXPECT_EQ(step_decimals(0.5), 1);
  EXPECT_EQ(step_decimals(20), 0);
}
