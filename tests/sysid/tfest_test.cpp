// tfest and oe: the paper's continuous models (eqs 17, 29, 30) recovered from sampled data.
#include "microrov/sysid/tfest.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "microrov/lti/lti.hpp"
#include "microrov/sysid/compare.hpp"
#include "microrov/sysid/oe.hpp"
#include "test_data.hpp"

namespace microrov::sysid {
namespace {

const lti::TransferFunction kEq30({0.001124, 0.0007853}, {1.0, 0.4956, 0.1273});  // z / F_t
const lti::TransferFunction kEq29({6.653e-5, 0.01068}, {1.0, 1.563, 0.3512});     // psi / F_diff
const lti::TransferFunction kEq17({0.01009}, {1.0, 3.475, 8.936, 3.483});         // psi / F_t

constexpr double kTs = 0.02;  // the vehicle's 50 Hz control rate

std::vector<double> times(std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = kTs * static_cast<double>(k);
  return t;
}

// A step of 10 units after 2 s at rest, 60 s in all.
IdData step_data(const lti::TransferFunction& g) {
  std::vector<double> u(3001, 0.0);
  for (std::size_t k = 100; k < u.size(); ++k) u[k] = 10.0;
  return IdData(u, lti::lsim(g, u, times(u.size())).y, kTs);
}

// The paper's Fig 5 kind of excitation.
IdData multistep_data(const lti::TransferFunction& g, std::uint64_t seed, double noise_fraction) {
  MultistepOptions o;
  o.duration_s = 120.0;
  o.ts = kTs;
  o.amplitude = 10.0;
  o.seed = seed;
  const std::vector<double> u = multistep(o);
  std::vector<double> y = lti::lsim(g, u, times(u.size())).y;
  if (noise_fraction > 0.0) {
    const double s = noise_fraction * std::sqrt(testing::variance(y));
    const std::vector<double> e = testing::white(y.size(), seed + 50);
    for (std::size_t k = 0; k < y.size(); ++k) y[k] += s * e[k];
  }
  return IdData(u, y, kTs);
}

std::string sig4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Every coefficient to 4 significant digits (as the paper prints them), and in fact far better.
void expect_recovered(const IdTf& m, const lti::TransferFunction& g, const char* what) {
  ASSERT_EQ(m.num.size(), g.num().size()) << what;
  ASSERT_EQ(m.den.size(), g.den().size()) << what;
  for (std::size_t k = 0; k < g.num().size(); ++k) {
    EXPECT_EQ(sig4(m.num[k]), sig4(g.num()[k])) << what << " num " << k;
    EXPECT_NEAR(m.num[k], g.num()[k], 1e-8 * std::abs(g.num()[k])) << what << " num " << k;
  }
  for (std::size_t k = 1; k < g.den().size(); ++k) {
    EXPECT_EQ(sig4(m.den[k]), sig4(g.den()[k])) << what << " den " << k;
    EXPECT_NEAR(m.den[k], g.den()[k], 1e-8 * std::abs(g.den()[k])) << what << " den " << k;
  }
}

TEST(Tfest, RecoversEq30AndEq29FromNoiseFreeStepData) {
  expect_recovered(tfest(step_data(kEq30), 2, 1), kEq30, "eq 30, step");
  expect_recovered(tfest(step_data(kEq29), 2, 1), kEq29, "eq 29, step");
  expect_recovered(tfest(multistep_data(kEq30, 1, 0.0), 2, 1), kEq30, "eq 30, multistep");
  expect_recovered(tfest(multistep_data(kEq29, 1, 0.0), 2), kEq29, "eq 29, multistep, default nz = np - 1");
}

TEST(Tfest, RecoversEq17ThreePolesNoZero) {
  const IdTf m = tfest(multistep_data(kEq17, 2, 0.0), 3, 0);
  expect_recovered(m, kEq17, "eq 17");
  EXPECT_GT(compare(m, multistep_data(kEq17, 3, 0.0)).fit_pct, 99.9999);
}

// With white measurement noise of 10 % of the output's standard deviation (SNR 20 dB) over the
// 120 s record: each coefficient within 3 estimated standard deviations, the DC gain within 2 %,
// the poles within 5 %, and the model's noise-free response within 1 % (fit >= 99 %) of the truth's.
// (Measured: |z| <= 1.6, DC gain <= 0.5 %, poles <= 2.4 %, fit >= 99.6 %.)
TEST(Tfest, RecoversEq30AndEq29FromNoisyDataWithinTolerance) {
  for (const auto& [g, name] : {std::pair{kEq30, "eq 30"}, std::pair{kEq29, "eq 29"}}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const IdTf m = tfest(multistep_data(g, seed, 0.1), 2, 1);
      const Eigen::VectorXd sd = m.standard_deviations();
      Eigen::VectorXd tr(4);
      tr << g.num()[0], g.num()[1], g.den()[1], g.den()[2];
      for (Eigen::Index j = 0; j < 4; ++j)
        EXPECT_LT(std::abs(m.parameters()(j) - tr(j)), 3.0 * sd(j)) << name << " seed " << seed << " parameter " << j;
      EXPECT_NEAR(lti::dcgain(m.tf()) / lti::dcgain(g), 1.0, 0.02) << name << " seed " << seed;
      const lti::Roots pe = lti::poles(m.tf()), pt = lti::poles(g);
      for (const lti::Complex& p : pt) {
        double best = 1e9;
        for (const lti::Complex& q : pe) best = std::min(best, std::abs(p - q) / std::abs(p));
        EXPECT_LT(best, 0.05) << name << " seed " << seed << " pole " << p;
      }
      const IdData clean = multistep_data(g, seed + 10, 0.0);
      EXPECT_GT(compare(m, clean).fit_pct, 99.0) << name << " seed " << seed;
      EXPECT_NEAR(m.report.fit_pct, 100.0 * (1.0 - std::sqrt(m.report.criteria.loss / testing::variance(multistep_data(g, seed, 0.1).y))), 1e-6);
    }
  }
}

// Data that do not start at rest (here: the mean removed) need the initial conditions.
TEST(Tfest, EstimatesInitialConditions) {
  const IdData raw = multistep_data(kEq30, 4, 0.0);
  const IdData d = detrend(raw, DetrendType::constant);
  const IdTf e = tfest(d, 2, 1);
  EXPECT_EQ(e.report.initial_condition, "estimate");
  EXPECT_EQ(e.report.parameters, 6u);  // 4 coefficients and 2 initial conditions, as MATLAB counts
  TfestOptions zero;
  zero.initial_condition = InitialCondition::zero;
  const IdTf z = tfest(d, 2, 1, zero);
  EXPECT_LT(e.report.criteria.loss, 0.5 * z.report.criteria.loss);
  EXPECT_GT(compare(e, d).fit_pct, 95.0);
  EXPECT_THROW(tfest(d, 2, 3), std::invalid_argument);
  EXPECT_THROW(tfest(d, 0, 0), std::invalid_argument);
}

TEST(Oe, RecoversADiscreteOutputErrorModel) {
  // y = (0.1 q^-2 + 0.05 q^-3) / (1 - 1.6 q^-1 + 0.68 q^-2) u + e, white e: [nb nf nk] = [2 2 2].
  const Poly b{0.0, 0.0, 0.1, 0.05}, f{1.0, -1.6, 0.68};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const std::size_t n = 3000;
    const std::vector<double> u = random_binary(1.0, 3, n, seed);
    std::vector<double> y = filter(b, f, u);
    const std::vector<double> e = testing::white(n, seed + 9);
    for (std::size_t k = 0; k < n; ++k) y[k] += 0.1 * e[k];
    const PolyModel m = oe(IdData(u, y, 0.1), OeOrders{2, 2, 2});
    EXPECT_EQ(m.label(), "oe [2 2 2]");
    const Eigen::Vector4d tr(b[2], b[3], f[1], f[2]);
    const Eigen::VectorXd z = (m.parameters() - tr).cwiseQuotient(m.standard_deviations());
    EXPECT_LT(z.cwiseAbs().maxCoeff(), 3.0) << "seed " << seed;
    EXPECT_NEAR(m.noise_variance, 0.01, 0.001);
    EXPECT_EQ(m.b[0][0], 0.0);
    EXPECT_EQ(m.b[0][1], 0.0);
  }
}

}  // namespace
}  // namespace microrov::sysid
