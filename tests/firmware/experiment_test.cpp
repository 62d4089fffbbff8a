// Identification inputs: reproducible from the seed, the right shape.
#include "logic/experiment.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace fw = microrov::fw;

namespace {
std::vector<float> run(fw::Profile p, uint16_t seed, uint16_t step, uint32_t n) {
  fw::Experiment e;
  e.start(p, 100.0f, step, n, seed);
  std::vector<float> out;
  while (!e.done()) out.push_back(e.next());
  return out;
}
}  // namespace

TEST(Experiment, XorshiftKnownValues) {
  uint32_t s = 1;  // Marsaglia's xorshift32 (13, 17, 5) from 1
  EXPECT_EQ(fw::xorshift32(s), 270369u);
  EXPECT_EQ(fw::xorshift32(s), 67634689u);
}

TEST(Experiment, LfsrIsMaximumLength) {
  uint16_t s = 1;
  uint32_t period = 0;
  do {
    fw::lfsr16_step(s);
    ++period;
  } while (s != 1 && period < 70000);
  EXPECT_EQ(period, 65535u);
}

TEST(Experiment, ReproducibleFromTheSeed) {
  for (const fw::Profile p : {fw::Profile::multistep, fw::Profile::prbs}) {
    const auto a = run(p, 42, 5, 1000), b = run(p, 42, 5, 1000), c = run(p, 43, 5, 1000);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(a.size(), 1000u);
  }
}

TEST(Experiment, LevelsHoldForTheStepAndStayInTheAmplitude) {
  const auto m = run(fw::Profile::multistep, 7, 10, 2000);
  std::set<float> levels(m.begin(), m.end());
  for (float v : levels) EXPECT_TRUE(v == -100.0f || v == -50.0f || v == 0.0f || v == 50.0f || v == 100.0f) << v;
  EXPECT_GE(levels.size(), 4u);
  for (size_t k = 0; k < m.size(); ++k) {
    if (k % 10 != 0) {
      EXPECT_EQ(m[k], m[k - 1]) << k;  // changes only at step boundaries
    }
  }
  const auto p = run(fw::Profile::prbs, 7, 10, 2000);
  int highs = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_TRUE(p[k] == 100.0f || p[k] == -100.0f);
    if (k % 10 != 0) {
      EXPECT_EQ(p[k], p[k - 1]);
    }
    highs += p[k] > 0.0f;
  }
  EXPECT_GT(highs, 700);  // roughly balanced
  EXPECT_LT(highs, 1300);
}

TEST(Experiment, ZeroSeedStillRunsAndDoneGivesZero) {
  const auto z = run(fw::Profile::prbs, 0, 1, 100);
  EXPECT_EQ(z, run(fw::Profile::prbs, 1, 1, 100));
  fw::Experiment e;
  e.start(fw::Profile::multistep, 100.0f, 1, 1, 3);
  e.next();
  EXPECT_TRUE(e.done());
  EXPECT_EQ(e.next(), 0.0f);
}
