#include "microrov/excitation/signals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace microrov::excitation {
namespace {

TEST(Multistep, LevelsHoldsAndSeed) {
  MultistepOptions o;
  o.duration_s = 300.0;
  o.ts = 0.02;
  o.amplitude = 40.0;
  o.offset = 100.0;
  o.seed = 5;
  const auto u = multistep(o);
  EXPECT_EQ(u.size(), 15001u);
  std::set<double> levels(u.begin(), u.end());
  for (double v : levels) {
    const double rel = (v - 100.0) / 40.0;
    EXPECT_TRUE(rel == -1.0 || rel == -0.5 || rel == 0.0 || rel == 0.5 || rel == 1.0) << v;
  }
  EXPECT_GE(levels.size(), 4u);
  // Each hold lasts between min and max (the last may be cut by the end).
  std::size_t run = 0, start = static_cast<std::size_t>(o.start_hold_s / o.ts);
  for (std::size_t k = start + 1; k < u.size(); ++k) {
    ++run;
    if (u[k] != u[k - 1]) {
      EXPECT_GE(static_cast<double>(run) * o.ts, o.min_hold_s - 1e-9);
      EXPECT_LE(static_cast<double>(run) * o.ts, o.max_hold_s + o.ts);
      run = 0;
    }
  }
  EXPECT_EQ(multistep(o), u);
  o.seed = 6;
  EXPECT_NE(multistep(o), u);
}

TEST(Multistep, StepsOnTheGrid) {
  MultistepOptions o;
  o.duration_s = 200.0;
  o.ts = 0.02;
  o.step_grid_s = 0.1;
  o.start_hold_s = 2.03;  // rounded to 2.0
  o.seed = 3;
  const auto u = multistep(o);
  int steps = 0;
  for (std::size_t k = 1; k < u.size(); ++k) {
    if (u[k] == u[k - 1]) continue;
    ++steps;
    EXPECT_EQ(k % 5, 0u) << "step at sample " << k;
  }
  EXPECT_GT(steps, 10);
  EXPECT_NE(u[100], u[99]);  // the first step, after the 2 s rest
  o.step_grid_s = 0.03;      // 1.5 samples
  EXPECT_THROW(multistep(o), std::invalid_argument);
}

TEST(Prbs, HasMaximalPeriodAndBalance) {
  const int order = 7, period = (1 << order) - 1;
  const auto u = prbs(order, 1.0, 1, 3 * period, 1);
  for (int k = 0; k < period; ++k) EXPECT_EQ(u[static_cast<std::size_t>(k)], u[static_cast<std::size_t>(k + period)]);
  int ones = 0;
  for (int k = 0; k < period; ++k) ones += u[static_cast<std::size_t>(k)] > 0;
  EXPECT_EQ(ones, (period + 1) / 2);  // an m-sequence has one more 1 than 0s
  // No shorter period.
  for (int p = 1; p < period; ++p) {
    bool same = true;
    for (int k = 0; k < period && same; ++k) same = u[static_cast<std::size_t>(k)] == u[static_cast<std::size_t>(k + p)];
    EXPECT_FALSE(same) << "period " << p;
  }
  EXPECT_THROW(prbs(1, 1.0, 1, 10, 1), std::invalid_argument);
}

TEST(RandomBinary, HoldsAndAmplitude) {
  const auto u = random_binary(2.0, 5, 1000, 3);
  for (std::size_t k = 0; k < u.size(); ++k) {
    EXPECT_EQ(std::abs(u[k]), 2.0);
    if (k % 5 != 0) {
      EXPECT_EQ(u[k], u[k - 1]);
    }
  }
}

}  // namespace
}  // namespace microrov::excitation
