#include "microrov/tune/mpa.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <pagmo/algorithm.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

namespace microrov::tune {
namespace {

using pagmo::vector_double;

// Test functions of the MPA paper (d = 50 unless fixed), recording every evaluated point.
struct Bench {
  int kind = 1;  // 1 sphere, 5 Rosenbrock, 9 Rastrigin, 10 Ackley
  unsigned dim = 50;
  double lo = -100, hi = 100;
  std::shared_ptr<std::vector<vector_double>> seen;
  vector_double fitness(const vector_double& x) const {
    if (seen) seen->push_back(x);
    double f = 0.0;
    if (kind == 1) {
      for (double v : x) f += v * v;
    } else if (kind == 5) {
      for (std::size_t i = 0; i + 1 < x.size(); ++i)
        f += 100 * (x[i + 1] - x[i] * x[i]) * (x[i + 1] - x[i] * x[i]) + (x[i] - 1) * (x[i] - 1);
    } else if (kind == 9) {
      for (double v : x) f += v * v - 10 * std::cos(2 * M_PI * v) + 10;
    } else {
      double s1 = 0, s2 = 0;
      for (double v : x) {
        s1 += v * v;
        s2 += std::cos(2 * M_PI * v);
      }
      const double n = static_cast<double>(x.size());
      f = -20 * std::exp(-0.2 * std::sqrt(s1 / n)) - std::exp(s2 / n) + 20 + std::exp(1.0);
    }
    return {f};
  }
  std::pair<vector_double, vector_double> get_bounds() const { return {vector_double(dim, lo), vector_double(dim, hi)}; }
};

double run(Bench b, unsigned n, unsigned t, unsigned seed, unsigned long long* fevals = nullptr) {
  pagmo::population pop{pagmo::problem{b}, n, seed};
  pagmo::algorithm algo{Mpa(t, seed)};
  pop = algo.evolve(pop);
  if (fevals) *fevals = pop.get_problem().get_fevals();
  return pop.champion_f()[0];
}

TEST(Mpa, LevySigmaAndStepSchedule) {
  EXPECT_NEAR(Mpa::levy_sigma(1.5), 0.6965745026, 1e-9);
  EXPECT_DOUBLE_EQ(Mpa::cf(0, 500), 1.0);
  EXPECT_NEAR(Mpa::cf(100, 500), 0.9146, 1e-4);
  EXPECT_NEAR(Mpa::cf(250, 500), 0.5, 1e-12);
  EXPECT_NEAR(Mpa::cf(400, 500), 0.07615, 1e-5);
  EXPECT_NEAR(Mpa::cf(499, 500), 4.10e-6, 1e-8);
}

TEST(Mpa, PhasesByStrictThirds) {
  EXPECT_EQ(Mpa::phase(166, 500), Mpa::Phase::one);
  EXPECT_EQ(Mpa::phase(167, 500), Mpa::Phase::two);
  EXPECT_EQ(Mpa::phase(333, 500), Mpa::Phase::two);
  EXPECT_EQ(Mpa::phase(334, 500), Mpa::Phase::three);
  // T divisible by 3: t = T/3 is in neither strict range, so phase three.
  EXPECT_EQ(Mpa::phase(99, 300), Mpa::Phase::one);
  EXPECT_EQ(Mpa::phase(100, 300), Mpa::Phase::three);
  EXPECT_EQ(Mpa::phase(101, 300), Mpa::Phase::two);
  EXPECT_EQ(Mpa::phase(200, 300), Mpa::Phase::three);
}

TEST(Mpa, SpendsExactlyTwoEvaluationsPerAgentPerIteration) {
  unsigned long long fevals = 0;
  Bench b;
  b.dim = 5;
  run(b, 25, 40, 3, &fevals);
  EXPECT_EQ(fevals, 2ull * 25 * 40);
}

TEST(Mpa, EvaluatesOnlyInsideTheBoundsEvenOnAOneSidedBox) {
  Bench b;
  b.dim = 3;
  b.lo = 0.0;
  b.hi = 10.0;
  b.seen = std::make_shared<std::vector<vector_double>>();
  run(b, 20, 60, 5);
  ASSERT_EQ(b.seen->size(), 2u * 20 * 60);
  for (const auto& x : *b.seen)
    for (double v : x) {
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, 10.0);
    }
}

TEST(Mpa, BestSoFarNeverWorsensAndSeedsReproduce) {
  Bench b;
  b.dim = 10;
  pagmo::population pop{pagmo::problem{b}, 25, 9};
  Mpa mpa(100, 9);
  pagmo::population out = mpa.evolve(pop);
  const auto& log = mpa.get_log();
  ASSERT_EQ(log.size(), 100u);
  for (std::size_t i = 1; i < log.size(); ++i) EXPECT_LE(log[i], log[i - 1]);
  // The returned population holds the best position (marine memory keeps it).
  EXPECT_DOUBLE_EQ(out.champion_f()[0], log.back());
  EXPECT_EQ(run(b, 25, 100, 9), run(b, 25, 100, 9));
  EXPECT_NE(run(b, 25, 100, 9), run(b, 25, 100, 10));
}

// Loose statistical bands from reference runs of the original structure (N = 25, T = 500,
// d = 50): a broken move or loop structure lands far outside them.
double median_of(Bench b, unsigned runs) {
  std::vector<double> f;
  for (unsigned s = 1; s <= runs; ++s) f.push_back(run(b, 25, 500, s));
  std::sort(f.begin(), f.end());
  return f[f.size() / 2];
}

TEST(MpaStatistics, SphereRastriginAckley) {
  Bench sphere;
  EXPECT_LT(median_of(sphere, 5), 1e-15);  // reference mean 1.7e-21
  Bench rastrigin;
  rastrigin.kind = 9;
  rastrigin.lo = -5.12;
  rastrigin.hi = 5.12;
  EXPECT_EQ(median_of(rastrigin, 3), 0.0);  // reference: 0 in every run
  Bench ackley;
  ackley.kind = 10;
  ackley.lo = -32;
  ackley.hi = 32;
  EXPECT_LT(median_of(ackley, 3), 1e-8);  // reference mean 6.3e-12
}

TEST(MpaStatistics, RosenbrockSitsAtTheReferenceLevel) {
  Bench rosen;
  rosen.kind = 5;
  rosen.lo = -30;
  rosen.hi = 30;
  double sum = 0.0;
  const unsigned runs = 5;
  for (unsigned s = 1; s <= runs; ++s) sum += run(rosen, 25, 500, s);
  EXPECT_NEAR(sum / runs, 46.1, 2.0);  // reference mean 46.11, std 0.47: far from 0 but stable
}

}  // namespace
}  // namespace microrov::tune
