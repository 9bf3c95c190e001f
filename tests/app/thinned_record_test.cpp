// ThinnedRecord (app/thinned_record.h), the bounded record spacetime.vti is written from: every value
// kept exactly up to its cap; past it, uniform means of pairs of columns, never more than the cap; rows
// that arrive late (the anomaly) land in their own sample's column.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/spacetime_history.h"
#include "app/thinned_record.h"

using silo::app::ThinnedRecord;

namespace {
// A field whose value at sample k and bin j is known: 10 j + 0.001 k (NaN at bin 1 of every third sample).
std::vector<double> row(std::size_t k, std::size_t nh) {
  std::vector<double> v(nh);
  for (std::size_t j = 0; j < nh; ++j) v[j] = (j == 1 && k % 3 == 0) ? NAN : 10.0 * j + 0.001 * k;
  return v;
}
}  // namespace

TEST(ThinnedRecord, BelowItsCapEveryValueIsKeptExactly) {
  ThinnedRecord r(4, 2, 16);
  for (std::size_t k = 0; k < 16; ++k) {
    r.add_time(k, 0.5 * k);
    r.add_row(k, 0, row(k, 4));
  }
  EXPECT_EQ(r.stride(), 1u);
  ASSERT_EQ(r.columns(), 16u);
  const auto t = r.times_s();
  const auto v = r.field(0), untouched = r.field(1);
  for (std::size_t k = 0; k < 16; ++k) {
    EXPECT_EQ(t[k], 0.5 * k);
    for (std::size_t j = 0; j < 4; ++j) {
      const double want = row(k, 4)[j];
      if (std::isnan(want)) EXPECT_TRUE(std::isnan(v[k * 4 + j]));
      else EXPECT_EQ(v[k * 4 + j], want);
      EXPECT_TRUE(std::isnan(untouched[k * 4 + j])) << "a field never given stays NaN";
    }
  }
}

TEST(ThinnedRecord, PastItsCapColumnsAreUniformMeansAndNeverMoreThanTheCap) {
  // 1000 samples into a cap of 64: the stride doubles to 16 (1000 / 16 = 62.5 columns); column c is the
  // mean of samples 16c … 16c + 15 (of the finite ones at bin 1), its time their mean time.
  const std::size_t nh = 3, cap = 64, n = 1000;
  ThinnedRecord r(nh, 1, cap);
  for (std::size_t k = 0; k < n; ++k) {
    r.add_time(k, 0.01 * k);
    r.add_row(k, 0, row(k, nh));
    ASSERT_LE(r.columns(), cap) << "at sample " << k;
  }
  EXPECT_EQ(r.stride(), 16u);
  ASSERT_EQ(r.columns(), 63u);
  const auto t = r.times_s();
  const auto v = r.field(0);
  for (std::size_t c = 0; c < r.columns(); ++c) {
    const std::size_t lo = 16 * c, hi = std::min(n, lo + 16);
    double ts = 0, s0 = 0, s1 = 0;
    int n1 = 0;
    for (std::size_t k = lo; k < hi; ++k) {
      ts += 0.01 * k, s0 += row(k, nh)[0];
      if (k % 3) s1 += row(k, nh)[1], ++n1;
    }
    EXPECT_NEAR(t[c], ts / (hi - lo), 1e-12) << c;
    EXPECT_NEAR(v[c * nh], s0 / (hi - lo), 1e-12) << c;
    EXPECT_NEAR(v[c * nh + 1], s1 / n1, 1e-12) << c;
  }
  for (std::size_t c = 1; c + 1 < r.columns(); ++c) EXPECT_NEAR(t[c] - t[c - 1], 0.16, 1e-12) << "uniform in time";
}

TEST(ThinnedRecord, ALateRowLandsInItsOwnSamplesColumn) {
  // Field 1 arrives 5 samples late (as the anomaly does, after its baseline's delay), across a halving.
  ThinnedRecord r(1, 2, 8);
  for (std::size_t k = 0; k < 20; ++k) {
    r.add_time(k, k);
    r.add_row(k, 0, {static_cast<double>(k)});
    if (k >= 5) r.add_row(k - 5, 1, {static_cast<double>(k - 5)});
  }
  ASSERT_EQ(r.stride(), 4u);
  const auto a = r.field(0), b = r.field(1);
  EXPECT_EQ(a[0], 1.5);  // samples 0-3
  EXPECT_EQ(b[0], 1.5);  // the same samples, given late
  EXPECT_EQ(b[3], 13.0);  // samples 12-15, of which 12, 13 and 14 were given (15 would come at k = 20)
  EXPECT_TRUE(std::isnan(b[4])) << "samples 16-19 have no late row yet";
}

// The live panel's history (app/spacetime_history.h) keeps the whole time span, uniform in time, past
// its cap. It used to average pairs of the older half at each overflow: after 100 samples into 8
// columns its first column's time was 88.5 of 0-99, and the image showed nothing before it.
TEST(SpacetimeHistory, PastItsCapItKeepsTheWholeSpanUniformly) {
  silo::app::SpacetimeHistory h({0.5, 1.5, 2.5}, 8);
  for (std::size_t k = 0; k < 100; ++k)
    h.add(silo::analysis::Column{static_cast<double>(k), {1.0 * k, 2.0 * k}});  // short: the third bin is NaN
  EXPECT_LE(h.columns(), 8u);
  EXPECT_EQ(h.stride(), 16u);
  const std::vector<double> t = h.times_s(), vy = h.vy_m_per_s();
  ASSERT_EQ(t.size(), h.columns());
  ASSERT_EQ(vy.size(), 3 * t.size());
  for (std::size_t c = 0; c < t.size(); ++c) {
    const double first = 16.0 * c, last = std::min(16.0 * c + 15, 99.0);
    EXPECT_DOUBLE_EQ(t[c], 0.5 * (first + last)) << c;  // the mean time of the column's samples
    EXPECT_DOUBLE_EQ(vy[3 * c], t[c]) << c;
    EXPECT_DOUBLE_EQ(vy[3 * c + 1], 2 * t[c]) << c;
    EXPECT_TRUE(std::isnan(vy[3 * c + 2])) << c;
  }
}
