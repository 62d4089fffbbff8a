// armax: known-truth recovery of the paper's ARMAX(3,2,2,1) structure with coloured noise, the
// residual tests on it, and the TF-versus-ARMAX finding of Section 4 reproduced on known data.
#include "microrov/sysid/armax.hpp"

#include <gtest/gtest.h>

#include "microrov/sysid/arx.hpp"
#include "microrov/sysid/resid.hpp"
#include "test_data.hpp"

namespace microrov::sysid {
namespace {

// The paper's eqs 25-27 as the truth: A has poles at 0.980, 0.916 and 0.345, C's roots are a
// lightly damped pair of modulus 0.916, so the disturbance is strongly coloured.
const Poly kA{1.0, -2.241, 1.552, -0.3099};
const Poly kB{0.0, -3.201e-6, 6.678e-6};
const Poly kC{1.0, -1.778, 0.8392};

Eigen::VectorXd truth() {
  Eigen::VectorXd t(7);
  t << kA[1], kA[2], kA[3], kB[1], kB[2], kC[1], kC[2];
  return t;
}

// N = 5000, SNR 20 dB, a random binary input held 8 samples (the slow pole needs low frequencies).
IdData paper_armax_data(std::uint64_t seed, double* sigma) { return testing::armax_data(kA, kB, kC, 5000, 20.0, seed, 100.0, 8, sigma); }

TEST(Armax, RecoversAKnownArmax3221WithinThreeStandardDeviations) {
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    double sigma = 0.0;
    const IdData d = paper_armax_data(seed, &sigma);
    const PolyModel m = armax(d, ArmaxOrders(3, 2, 2, 1));
    ASSERT_EQ(m.parameter_count(), 7u);
    const Eigen::VectorXd z = (m.parameters() - truth()).cwiseQuotient(m.standard_deviations());
    for (Eigen::Index j = 0; j < z.size(); ++j)
      EXPECT_LT(std::abs(z(j)), 3.0) << "seed " << seed << " parameter " << m.parameter_names()[static_cast<std::size_t>(j)];
    worst = std::max(worst, z.cwiseAbs().maxCoeff());
    EXPECT_NEAR(m.noise_variance / (sigma * sigma), 1.0, 0.06) << "seed " << seed;
    // The stored form is MATLAB's: A and C monic, B with the delay's leading zero.
    EXPECT_EQ(m.a[0], 1.0);
    EXPECT_EQ(m.c[0], 1.0);
    EXPECT_EQ(m.b[0][0], 0.0);
    const ResidResult r = resid(m, d);
    EXPECT_TRUE(r.acf_pass) << "seed " << seed << ": " << r.acf_violations << " ACF lags outside";
    EXPECT_TRUE(r.ccf_pass) << "seed " << seed;
    RecordProperty("max_abs_z_seed" + std::to_string(seed), std::to_string(z.cwiseAbs().maxCoeff()));
  }
  RecordProperty("max_abs_z", std::to_string(worst));
}

// ARX of the same orders has no noise model beyond 1/A: its residuals stay coloured.
TEST(Armax, ArxOfTheSameOrdersFailsTheWhitenessTest) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    double sigma = 0.0;
    const IdData d = paper_armax_data(seed, &sigma);
    const ResidResult r = resid(arx(d, ArxOrders(3, 2, 1)), d);
    EXPECT_FALSE(r.acf_pass) << "seed " << seed;
    EXPECT_GT(r.max_abs_acf, 2.0 * r.acf_bound) << "seed " << seed;
    RecordProperty("arx_acf_violations_seed" + std::to_string(seed), r.acf_violations);
  }
}

TEST(Armax, ReportsItsIterations) {
  double sigma = 0.0;
  const IdData d = paper_armax_data(2, &sigma);
  const PolyModel start = armax_initial(d, ArmaxOrders(3, 2, 2, 1));
  const PolyModel m = armax(d, ArmaxOrders(3, 2, 2, 1));
  ASSERT_GE(m.report.iterations, 1);
  ASSERT_EQ(m.report.history.size(), static_cast<std::size_t>(m.report.iterations));
  double prev = m.report.initial_loss;
  for (const IterationRecord& h : m.report.history) {
    EXPECT_LT(h.loss, prev);  // every accepted step lowers the loss
    prev = h.loss;
  }
  EXPECT_DOUBLE_EQ(prev, m.report.criteria.loss);
  EXPECT_EQ(m.report.termination, "near (local) minimum: expected improvement below tolerance");
  EXPECT_LT(m.report.history.back().expected_improvement_pct, 0.01);
  EXPECT_EQ(m.report.parameters, 9u);  // 7 coefficients and 2 initial conditions
  EXPECT_EQ(m.report.samples, 4997u);
  EXPECT_GT(m.report.fit_pct, 0.0);
  // The start is already close: the iterations refine, they do not rescue.
  EXPECT_LT((start.parameters() - truth()).norm(), 0.5);

  SearchOptions few;
  few.max_iterations = 1;
  few.tolerance = 0.0;
  const PolyModel one = armax(d, ArmaxOrders(3, 2, 2, 1), PemOptions{InitialCondition::estimate, few});
  EXPECT_EQ(one.report.iterations, 1);
  EXPECT_EQ(one.report.termination, "maximum number of iterations reached");
}

// A non-minimum-phase C is not identifiable from the output spectrum: the estimate is its
// minimum-phase mirror (roots reflected into the unit circle), with the variance scaled by the
// squared modulus of the reflected root, lambda' = lambda |z|^2.
TEST(Armax, KeepsCStableByReflectingItsRoots) {
  const Poly a{1.0, -0.7}, b{0.0, 1.0}, c{1.0, -2.5, 1.0};  // C roots 2 and 0.5
  double sigma = 0.0;
  const IdData d = testing::armax_data(a, b, c, 5000, 10.0, 21, 1.0, 1, &sigma);
  const PolyModel m = armax(d, ArmaxOrders(1, 1, 2, 1));
  const Poly mirror = polystab(c);  // roots 0.5 and 0.5: 1 - q^-1 + 0.25 q^-2
  EXPECT_NEAR(mirror[1], -1.0, 1e-12);
  EXPECT_NEAR(mirror[2], 0.25, 1e-12);
  const Poly cs = m.c_std();
  EXPECT_NEAR(m.c[1], mirror[1], 3.0 * cs[1]);
  EXPECT_NEAR(m.c[2], mirror[2], 3.0 * cs[2]);
  EXPECT_TRUE(is_stable_z_inverse(m.c));
  EXPECT_NEAR(m.noise_variance / (4.0 * sigma * sigma), 1.0, 0.06);
  EXPECT_NEAR(m.a[1], a[1], 3.0 * m.a_std()[1]);
}

TEST(Armax, WithoutANoiseModelItIsArx) {
  double sigma = 0.0;
  const IdData d = paper_armax_data(3, &sigma);
  const PolyModel m = armax(d, ArmaxOrders(3, 2, 0, 1));
  const PolyModel l = arx(d, ArxOrders(3, 2, 1));
  EXPECT_LT((m.parameters() - l.parameters()).norm(), 1e-6 * l.parameters().norm());
}

TEST(Armax, ZeroInitialConditionsAreAnOption) {
  double sigma = 0.0;
  const IdData d = paper_armax_data(4, &sigma);
  const PolyModel m = armax(d, ArmaxOrders(3, 2, 2, 1), PemOptions{InitialCondition::zero, {}});
  EXPECT_EQ(m.report.initial_condition, "zero");
  EXPECT_EQ(m.report.parameters, 7u);
  EXPECT_NEAR(m.noise_variance / (sigma * sigma), 1.0, 0.1);
  EXPECT_TRUE(is_stable_z_inverse(m.c));
}

}  // namespace
}  // namespace microrov::sysid
