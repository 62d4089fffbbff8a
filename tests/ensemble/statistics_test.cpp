#include "microrov/ensemble/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace microrov::ensemble {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Statistics, WilsonMatchesClosedForms) {
  const double z = 1.959963984540054, z2 = z * z;
  // All failures or all passes: the interval's far end is z^2 / (n + z^2) from the estimate.
  const Interval none = wilson(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, z2 / (10.0 + z2), 1e-15);
  const Interval all = wilson(40, 40);
  EXPECT_NEAR(all.lo, 40.0 / (40.0 + z2), 1e-15);
  EXPECT_EQ(all.hi, 1.0);
  // 5 of 10, and 81 of 263 (tabulated 95 % Wilson intervals).
  const Interval half = wilson(5, 10);
  EXPECT_NEAR(half.lo, 0.2366, 5e-5);
  EXPECT_NEAR(half.hi, 0.7634, 5e-5);
  const Interval w = wilson(81, 263);
  EXPECT_NEAR(w.lo, 0.2553, 5e-5);
  EXPECT_NEAR(w.hi, 0.3662, 5e-5);
  // Symmetric in successes and failures.
  const Interval a = wilson(3, 17), b = wilson(14, 17);
  EXPECT_NEAR(a.lo, 1.0 - b.hi, 1e-15);
  EXPECT_NEAR(a.hi, 1.0 - b.lo, 1e-15);
  EXPECT_THROW(wilson(0, 0), std::invalid_argument);
  EXPECT_THROW(wilson(3, 2), std::invalid_argument);
}

TEST(Statistics, PercentileIsMatlabsPrctile) {
  const std::vector<double> x{10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_DOUBLE_EQ(percentile(x, 50), 5.5);
  EXPECT_DOUBLE_EQ(percentile(x, 25), 3.0);
  EXPECT_DOUBLE_EQ(percentile(x, 30), 3.5);
  EXPECT_DOUBLE_EQ(percentile(x, 5), 1.0);   // below the first point: the minimum
  EXPECT_DOUBLE_EQ(percentile(x, 95), 10.0);  // above the last: the maximum
  EXPECT_DOUBLE_EQ(percentile({4.0}, 90), 4.0);
  // Failed samples are +inf: a percentile they reach is not reached.
  EXPECT_DOUBLE_EQ(percentile({1, 2, inf}, 50), 2.0);
  EXPECT_EQ(percentile({1, 2, inf}, 70), inf);
  EXPECT_EQ(percentile({inf, inf}, 50), inf);
  EXPECT_THROW(percentile({1, std::nan("")}, 50), std::invalid_argument);
  EXPECT_THROW(percentile({}, 50), std::invalid_argument);
}

TEST(Statistics, SpearmanRanksWithTies) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {1, 8, 27, 64}), 1.0);  // monotone, not linear
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  EXPECT_NEAR(spearman({1, 2, 2, 3}, {1, 2, 3, 4}), 4.5 / std::sqrt(22.5), 1e-15);
  EXPECT_EQ(spearman({1, 2, 3}, {5, 5, 5}), 0.0);
  EXPECT_EQ(ranks({3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3}, {1, 2, inf}), 1.0);
}

}  // namespace
}  // namespace microrov::ensemble
