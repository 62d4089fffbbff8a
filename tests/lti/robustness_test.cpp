// Disk margins, the H-infinity norm, mu and the MIMO loop: closed forms, published values, and
// the exact norm against dense grids.
#include "microrov/lti/robustness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "microrov/lti/discretize.hpp"
#include "microrov/lti/frequency_response.hpp"
#include "microrov/lti/margin.hpp"
#include "microrov/lti/minreal.hpp"
#include "microrov/lti/mu.hpp"
#include "microrov/lti/transfer_matrix.hpp"

namespace microrov::lti {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();

StateSpace ss(Eigen::MatrixXd a, Eigen::MatrixXd b, Eigen::MatrixXd c, Eigen::MatrixXd d, double ts = 0.0) {
  return StateSpace(std::move(a), std::move(b), std::move(c), std::move(d), ts);
}

// The spinning satellite of MATLAB's diskmargin documentation (a = 10).
StateSpace satellite() {
  Eigen::MatrixXd a(2, 2), c(2, 2);
  a << 0, 10, -10, 0;
  c << 1, 10, -10, 1;
  return ss(a, Eigen::MatrixXd::Identity(2, 2), c, Eigen::MatrixXd::Zero(2, 2));
}

StateSpace static_gain(const Eigen::MatrixXd& k) { return ss(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, k.cols()), Eigen::MatrixXd(k.rows(), 0), k); }

// ---- the H-infinity norm -------------------------------------------------------------------

TEST(PeakGain, SecondOrderResonanceHasItsClosedForm) {
  // wn^2 / (s^2 + 2 z wn s + wn^2) peaks at wn sqrt(1 - 2 z^2) with 1 / (2 z sqrt(1 - z^2)).
  for (double z : {0.01, 0.1, 0.3, 0.6}) {
    const double wn = 7.0;
    const PeakGain g = hinfnorm(tf2ss(TransferFunction({wn * wn}, {1.0, 2 * z * wn, wn * wn})));
    EXPECT_NEAR(g.value, 1.0 / (2 * z * std::sqrt(1 - z * z)), 1e-9 * g.value) << "zeta " << z;
    EXPECT_NEAR(g.frequency, wn * std::sqrt(1 - 2 * z * z), 1e-4) << "zeta " << z;
  }
  // Past zeta = 1/sqrt(2) the peak is the DC gain.
  const PeakGain dc = hinfnorm(tf2ss(TransferFunction({4.0}, {1.0, 3.0, 2.0})));
  EXPECT_NEAR(dc.value, 2.0, 1e-12);
  EXPECT_EQ(dc.frequency, 0.0);
}

TEST(PeakGain, ANarrowResonanceBetweenGridPointsIsFound) {
  // zeta = 1e-5 at 1234.5 rad/s: a peak of 5e4 whose half-power width is 0.025 rad/s.
  const double wn = 1234.5, z = 1e-5;
  const TransferFunction g = make_tf_trimmed(polymul({1.0}, {wn * wn}), polymul({1.0, 1.0}, {1.0, 2 * z * wn, wn * wn}), 0.0);
  const PeakGain p = hinfnorm(tf2ss(g));
  const double exact = std::abs(g(Complex(0, wn * std::sqrt(1 - 2 * z * z))));
  EXPECT_GE(p.value, exact * (1 - 1e-6));
  EXPECT_NEAR(p.frequency, wn, 0.01);
}

TEST(PeakGain, IsNeverBelowADenseGridOnRandomModels) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 6, m = 1 + trial % 3, p = 1 + (trial / 3) % 3;
    const bool discrete = trial % 2 == 1;
    Eigen::MatrixXd a(n, n), b(n, m), c(p, n), d(p, m);
    for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n01(rng);
    for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = n01(rng);
    for (Eigen::Index i = 0; i < c.size(); ++i) c.data()[i] = n01(rng);
    for (Eigen::Index i = 0; i < d.size(); ++i) d.data()[i] = trial % 4 == 0 ? 0.0 : n01(rng);
    // Shift the spectrum into the stable region.
    const double rho = Eigen::EigenSolver<Eigen::MatrixXd>(a).eigenvalues().cwiseAbs().maxCoeff();
    if (discrete) a /= 1.05 * rho; else a -= (Eigen::EigenSolver<Eigen::MatrixXd>(a).eigenvalues().real().maxCoeff() + 0.05 + 0.1 * rho) * Eigen::MatrixXd::Identity(n, n);
    const StateSpace sys = ss(a, b, c, d, discrete ? 0.1 : 0.0);
    const PeakGain g = hinfnorm(sys);
    double grid = 0.0;
    const std::vector<double> w = discrete ? logspace(-4, std::log10(std::numbers::pi / 0.1), 4000) : logspace(-4, 4, 4000);
    for (const Eigen::VectorXd& s : sigma(sys, w)) grid = std::max(grid, s(0));
    EXPECT_GE(g.value, grid * (1 - 1e-12)) << "trial " << trial;
    EXPECT_LE(g.value, grid * 1.02 + 1e-12) << "trial " << trial;  // the grid is dense: it is close
    // The value is attained where it says.
    if (!std::isinf(g.frequency)) {
      EXPECT_NEAR(sigma(sys, {g.frequency})[0](0), g.value, 1e-8 * g.value) << "trial " << trial;
    }
  }
}

TEST(PeakGain, DiscreteFirstOrderPeaksAtDcOrNyquist) {
  const double ts = 0.05;
  const PeakGain low = hinfnorm(tf2ss(TransferFunction({1.0}, {1.0, -0.5}, ts)));  // 1/(z - 0.5): 2 at z = 1
  EXPECT_NEAR(low.value, 2.0, 1e-12);
  EXPECT_NEAR(low.frequency, 0.0, 1e-9);
  const PeakGain high = hinfnorm(tf2ss(TransferFunction({1.0}, {1.0, 0.5}, ts)));  // 1/(z + 0.5): 2 at z = -1
  EXPECT_NEAR(high.value, 2.0, 1e-12);
  EXPECT_NEAR(high.frequency, std::numbers::pi / ts, 1e-9);
}

TEST(PeakGain, PolesOnTheAxisOrUnstableAreInfinite) {
  EXPECT_TRUE(std::isinf(peak_gain(tf2ss(TransferFunction({1.0}, {1.0, 0.0}))).value));          // integrator
  EXPECT_TRUE(std::isinf(peak_gain(tf2ss(TransferFunction({1.0}, {1.0, 0.0, 4.0}))).value));     // +/- 2j
  EXPECT_TRUE(std::isinf(peak_gain(tf2ss(TransferFunction({1.0}, {1.0, -1.0}, 0.1))).value));    // z = 1
  // L-infinity of an unstable model is finite, H-infinity is not.
  const StateSpace unstable = tf2ss(TransferFunction({1.0}, {1.0, -1.0}));
  EXPECT_NEAR(peak_gain(unstable).value, 1.0, 1e-12);
  EXPECT_TRUE(std::isinf(hinfnorm(unstable).value));
}

TEST(Bilinear, KeepsTheFrequencyResponseWithWarpedFrequency) {
  const double ts = 0.2;
  const StateSpace d = tf2ss(c2d(TransferFunction({1.0, 2.0}, {1.0, 0.4, 3.0}), ts));
  const StateSpace c = bilinear_to_continuous(d);
  for (double w : {0.0, 0.3, 1.7, 5.0, 15.0}) {
    const Complex gd = freqresp(d, w)(0, 0), gc = freqresp(c, std::tan(w * ts / 2))(0, 0);
    EXPECT_NEAR(std::abs(gd - gc), 0.0, 1e-12 * std::abs(gd)) << "w " << w;
  }
}

// ---- SISO disk margins ---------------------------------------------------------------------

TEST(DiskMargin, BalancedDiskOfAnIntegratorLoopHasItsClosedForm) {
  // L = k / (s (s + 1)): |S - 1/2|^2 = 1/4 (1 + 4 k x / ((k - x)^2 + x)), x = w^2, largest at w = sqrt(k):
  // alpha = 2 / sqrt(1 + 4k). k = 2: alpha = 2/3, gain [1/2, 2], phase 2 atan(1/3).
  const DiskMargin m = diskmargin(TransferFunction({2.0}, {1.0, 1.0, 0.0}));
  EXPECT_NEAR(m.alpha, 2.0 / 3.0, 1e-10);
  EXPECT_NEAR(m.gain_margin_low, 0.5, 1e-10);
  EXPECT_NEAR(m.gain_margin_high, 2.0, 1e-9);
  EXPECT_NEAR(m.phase_margin_deg, 2 * std::atan(1.0 / 3.0) * deg, 1e-8);
  ASSERT_TRUE(m.frequency.has_value());
  EXPECT_NEAR(*m.frequency, std::sqrt(2.0), 1e-4);
  // Classical margins of the same loop: infinite gain margin, 38.7 deg; the disk says 36.9 deg and
  // 6 dB once gain and phase vary together.
  const Margins c = margin(TransferFunction({2.0}, {1.0, 1.0, 0.0}));
  EXPECT_TRUE(std::isinf(c.gain_margin));
  EXPECT_GT(c.phase_margin_deg, m.phase_margin_deg);
}

TEST(DiskMargin, SkewOneIsTheDistanceToMinusOneAndSkewMinusOneTheComplementaryPeak) {
  // L = 3 / (s + 1): S = (s + 1)/(s + 4), ||S|| = 1 (at w -> inf); T = 3/(s + 4), ||T|| = 3/4 at DC.
  const TransferFunction l({3.0}, {1.0, 1.0});
  const DiskMargin s1 = diskmargin(l, 1.0);
  EXPECT_NEAR(s1.alpha, 1.0, 1e-10);
  EXPECT_NEAR(s1.gain_margin_low, 0.5, 1e-10);  // 1 / (1 + alpha)
  EXPECT_TRUE(std::isinf(s1.gain_margin_high));
  EXPECT_NEAR(s1.phase_margin_deg, 60.0, 1e-8);  // 2 asin(alpha / 2)
  const DiskMargin sm1 = diskmargin(l, -1.0);
  EXPECT_NEAR(sm1.alpha, 4.0 / 3.0, 1e-10);
  EXPECT_EQ(sm1.gain_margin_low, 0.0);             // 1 - alpha < 0: the disk holds zero gain
  EXPECT_NEAR(sm1.gain_margin_high, 7.0 / 3.0, 1e-9);  // 1 + alpha
  EXPECT_NEAR(sm1.phase_margin_deg, std::acos(1.0 - 0.5 * (16.0 / 9.0)) * deg, 1e-8);
  EXPECT_NEAR(*sm1.frequency, 0.0, 1e-9);
  // Balanced: S - 1/2 = (s - 2)/(2 (s + 4)) peaks at infinite frequency with 1/2: alpha = 2.
  const DiskMargin s0 = diskmargin(l);
  EXPECT_NEAR(s0.alpha, 2.0, 1e-10);
  EXPECT_EQ(s0.gain_margin_low, 0.0);
  EXPECT_TRUE(std::isinf(s0.gain_margin_high));
  EXPECT_NEAR(s0.phase_margin_deg, 90.0, 1e-8);
  EXPECT_TRUE(std::isinf(*s0.frequency));
}

TEST(DiskMargin, MatchesTheTutorialPapersExample) {
  // Seiler, Packard and Gahinet (2020), and python-control's disk_margins test: L = 25/(s^3 + 10 s^2
  // + 10 s + 10) has alpha 0.46, +/-4.05 dB, +/-25.8 deg at 1.94 rad/s, while its classical gain
  // margin is 11.1 dB: the loop cannot take the gain and phase variation together.
  const TransferFunction l({25.0}, {1.0, 10.0, 10.0, 10.0});
  const DiskMargin m = diskmargin(l);
  EXPECT_NEAR(m.alpha, 0.46, 0.005);
  EXPECT_NEAR(m.gain_margin_high_db(), 4.05, 0.01);
  EXPECT_NEAR(m.gain_margin_low_db(), -4.05, 0.01);
  EXPECT_NEAR(m.phase_margin_deg, 25.8, 0.05);
  EXPECT_NEAR(*m.frequency, 1.94, 0.02);  // published from a grid; the exact peak is at 1.955
  double grid = 0.0;
  for (double w : logspace(-1, 2, 20001)) grid = std::max(grid, std::abs(1.0 / (1.0 + l(Complex(0, w))) - 0.5));
  EXPECT_NEAR(m.alpha, 1.0 / grid, 1e-6);
  EXPECT_GT(margin(l).gain_margin_db, 11.0);
}

TEST(DiskMargin, DiscreteIntegratorLoopTouchesAtNyquist) {
  // L = k/(z - 1), k = 1/2: S - 1/2 = (z - 1.5) / (2 (z - 0.5)), largest at z = -1 with 5/6:
  // alpha = 6/5, and gain up to (2 + alpha)/(2 - alpha) = 4 = the classical gain margin 2/k.
  const double ts = 0.1;
  const DiskMargin m = diskmargin(TransferFunction({0.5}, {1.0, -1.0}, ts));
  EXPECT_NEAR(m.alpha, 1.2, 1e-10);
  EXPECT_NEAR(m.gain_margin_high, 4.0, 1e-9);
  EXPECT_NEAR(*m.frequency, std::numbers::pi / ts, 1e-9);
}

TEST(DiskMargin, DiscretisedLoopApproachesTheContinuousOne) {
  const TransferFunction g({2.0}, {1.0, 1.0, 0.0});
  for (double ts : {0.01, 0.001}) {
    const DiskMargin m = diskmargin(c2d(g, ts));
    EXPECT_NEAR(m.alpha, 2.0 / 3.0, 2.0 * ts) << "ts " << ts;  // zoh's half-sample delay costs O(ts)
    EXPECT_LT(m.alpha, 2.0 / 3.0) << "ts " << ts;
  }
}

TEST(DiskMargin, UnstableLoopHasNoMargin) {
  const DiskMargin m = diskmargin(TransferFunction({10.0}, {1.0, 3.0, 3.0, 1.0}));  // k = 10 > 8
  EXPECT_EQ(m.alpha, 0.0);
  EXPECT_EQ(m.gain_margin_low, 1.0);
  EXPECT_EQ(m.gain_margin_high, 1.0);
  EXPECT_EQ(m.phase_margin_deg, 0.0);
  EXPECT_FALSE(m.frequency.has_value());
}

TEST(DiskMargin, GainAndPhaseFollowFromAlphaAndSkew) {
  // Every gain in the interval and every phase up to the margin keeps |d| <= alpha.
  for (double skew : {-0.5, 0.0, 0.7}) {
    for (double alpha : {0.1, 0.5, 1.0}) {
      const DiskMargin m = disk_margin_of(alpha, skew);
      auto delta = [&](Complex f) { return std::abs(2.0 * (f - 1.0) / ((1.0 - skew) + (1.0 + skew) * f)); };
      EXPECT_NEAR(delta(m.gain_margin_low), alpha, 1e-12);
      if (!std::isinf(m.gain_margin_high)) {
        EXPECT_NEAR(delta(m.gain_margin_high), alpha, 1e-12);
      }
      EXPECT_NEAR(delta(std::polar(1.0, m.phase_margin_deg / deg)), alpha, 1e-12);
    }
  }
  // alpha = 2 with round-off (1 / ||S - 1/2|| of a loop whose S - 1/2 peaks at exactly 1/2) still
  // reaches zero and infinite gain.
  const DiskMargin two = disk_margin_of(2.0 * (1.0 - 2e-16));
  EXPECT_EQ(two.gain_margin_low, 0.0);
  EXPECT_TRUE(std::isinf(two.gain_margin_high));
  EXPECT_TRUE(std::isfinite(disk_margin_of(1.99).gain_margin_high));
  EXPECT_THROW(disk_margin_of(-1.0), std::invalid_argument);
  EXPECT_THROW(diskmargin(TransferFunction({1.0}, {1.0, 1.0}), std::nan("")), std::invalid_argument);
}

// ---- mu ------------------------------------------------------------------------------------

TEST(Mu, RankOneMatrixHasTheSumOfProducts) {
  // mu(u v^H) = sum |u_i| |v_i| for a diagonal complex structure (Packard and Doyle 1993).
  for (int n : {2, 3, 4}) {
    Eigen::VectorXcd u(n), v(n);
    for (int i = 0; i < n; ++i) u(i) = Complex(1.0 + i, 0.5 * i - 1.0), v(i) = Complex(0.3 * i - 0.7, 2.0 - i);
    const MuBound m = mu_diagonal(u * v.adjoint());
    const double exact = (u.cwiseAbs().array() * v.cwiseAbs().array()).sum();
    EXPECT_NEAR(m.upper, exact, (n == 2 ? 1e-12 : 1e-6) * exact) << n << " x " << n;
    EXPECT_LE(m.lower, m.upper);
  }
}

TEST(Mu, TriangularMatrixHasItsLargestDiagonalEntry) {
  Eigen::Matrix2cd t;
  t << Complex(0.5, 0.2), 0.0, Complex(30.0, -4.0), Complex(-0.1, 0.9);
  const MuBound m = mu_diagonal(t);
  EXPECT_NEAR(m.upper, std::abs(t(1, 1)), 1e-6);
  EXPECT_NEAR(m.lower, std::abs(t(1, 1)), 1e-12);
  Eigen::Matrix3cd t3 = Eigen::Matrix3cd::Zero();
  t3 << 0.4, 0, 0, 5, Complex(0, -0.6), 0, -7, 2, 0.3;
  EXPECT_NEAR(mu_diagonal(t3).upper, 0.6, 1e-6);
  EXPECT_THROW(mu_diagonal(Eigen::MatrixXcd(2, 3)), std::invalid_argument);
}

// ---- the MIMO loop -------------------------------------------------------------------------

TEST(FeedbackLoop, SensitivityAndComplementaryAddToIdentity) {
  const FeedbackLoop f = feedback_loop(satellite(), static_gain(Eigen::MatrixXd::Identity(2, 2)));
  EXPECT_TRUE(f.stable);
  for (double w : {0.0, 0.5, 3.0, 40.0}) {
    const Eigen::MatrixXcd sum = freqresp(f.output_sensitivity, w) + freqresp(f.complementary, w);
    EXPECT_NEAR((sum - Eigen::MatrixXcd::Identity(2, 2)).norm(), 0.0, 1e-12) << "w " << w;
  }
  // A - B C = -I: both closed-loop poles at -1.
  for (const Complex& p : f.poles) EXPECT_NEAR(std::abs(p - Complex(-1.0, 0.0)), 0.0, 1e-9);
}

// mu for two complex scalars by brute force: max over theta of rho(M diag(1, exp(j theta))).
double mu_by_search(const Eigen::MatrixXcd& m) {
  double best = 0.0;
  for (int t = 0; t < 20000; ++t) {
    Eigen::Matrix2cd u = Eigen::Matrix2cd::Identity();
    u(1, 1) = std::polar(1.0, 2.0 * std::numbers::pi * t / 20000);
    best = std::max(best, Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(m * u, false).eigenvalues().cwiseAbs().maxCoeff());
  }
  return best;
}

TEST(Robustness, SpinningSatelliteHasGoodLoopAtATimeAndPoorMultiloopMargins) {
  // K = I (MATLAB's "MIMO Stability Margins for Spinning Satellite"): each loop alone has S_ii =
  // s/(s + 1), so alpha = 2 (gain 0 to inf, 90 deg). With both channels perturbed, S - I/2 =
  // I/2 - C/(s + 1) is normal, mu is its spectral radius max |1/2 + (-1 + 10j) x| over x = 1/(1 + jw):
  // x runs on the circle of centre and radius 1/2, so mu = 5 + sqrt(101)/2 and alpha = 0.0998
  // (+/-0.87 dB, +/-5.7 deg; MATLAB prints 0.0997), reached at a low frequency, not at DC.
  const LoopRobustness r = robustness(satellite(), static_gain(Eigen::MatrixXd::Identity(2, 2)));
  ASSERT_TRUE(r.stable);
  for (const auto* side : {&r.input_loop_at_a_time, &r.output_loop_at_a_time})
    for (const DiskMargin& m : *side) {
      EXPECT_NEAR(m.alpha, 2.0, 1e-9);
      EXPECT_NEAR(m.phase_margin_deg, 90.0, 1e-6);
    }
  const double mu = 5.0 + std::sqrt(101.0) / 2.0;
  // The worst point: lambda = j mu, x = (lambda - 1/2) / (-1 + 10j), w = Im(1/x).
  const double w_worst = (1.0 / ((Complex(0.0, mu) - 0.5) / Complex(-1.0, 10.0))).imag();
  for (const MultiloopMargin* mm : {&r.input_multiloop, &r.output_multiloop}) {
    EXPECT_NEAR(mm->margin.alpha, 1.0 / mu, 1e-9);
    EXPECT_NEAR(mm->margin.gain_margin_high_db(), 0.867, 0.001);
    EXPECT_NEAR(mm->margin.phase_margin_deg, 2.0 * std::atan(0.5 / mu) * deg, 1e-9);
    EXPECT_NEAR(*mm->margin.frequency, w_worst, 1e-4);
    EXPECT_TRUE(mm->certified);
  }
}

TEST(Robustness, SpinningSatelliteWithCouplingControllerMatchesMatlab) {
  // MATLAB's diskmargin documentation ("Disk Margins of MIMO Feedback Loop") and python-control's
  // disk_margins test, K = [[1, -2], [0, 1]]: multiloop margin at the plant output 0.3754, 3.3 dB,
  // 21.26 deg on their frequency grids. The exact value, mu searched over all diagonal unitary
  // scalings at the worst frequency (DC), is 0.37615 (21.30 deg).
  Eigen::MatrixXd k(2, 2);
  k << 1, -2, 0, 1;
  const LoopRobustness r = robustness(satellite(), static_gain(k));
  ASSERT_TRUE(r.stable);
  const FeedbackLoop f = feedback_loop(satellite(), static_gain(k));
  Eigen::MatrixXcd m0 = freqresp(f.output_sensitivity, 0.0);
  m0.diagonal().array() -= 0.5;
  EXPECT_NEAR(r.output_multiloop.margin.alpha, 1.0 / mu_by_search(m0), 1e-6);
  EXPECT_NEAR(r.output_multiloop.margin.alpha, 0.3754, 1e-3);
  EXPECT_NEAR(r.output_multiloop.margin.gain_margin_high_db(), 3.3, 0.05);
  EXPECT_NEAR(r.output_multiloop.margin.phase_margin_deg, 21.26, 0.05);
  EXPECT_TRUE(r.output_multiloop.certified);
  EXPECT_NEAR(r.input_multiloop.margin.alpha, r.output_multiloop.margin.alpha, 1e-3);
  // Loop at a time the same loop looks far better.
  for (const DiskMargin& dm : r.output_loop_at_a_time) EXPECT_GT(dm.alpha, 2.0 * r.output_multiloop.margin.alpha);
}

TEST(Robustness, TriangularLoopsMultiloopMarginIsTheWorstLoop) {
  // A lower-triangular plant with a diagonal controller: det(I + L) factors, so perturbing both
  // channels can do no more than the worse channel alone, however strong the coupling.
  const TransferFunction g11({1.0}, {1.0, 1.0, 0.0}), g22({3.0}, {1.0, 2.0}), g21({50.0}, {1.0, 1.0});
  const TransferFunction zero({0.0}, {1.0});
  const StateSpace p = realize({{g11, zero}, {g21, g22}});
  const StateSpace k = realize({{TransferFunction({2.0}, {1.0}), zero}, {zero, TransferFunction({1.0, 1.0}, {1.0, 0.0})}});
  const LoopRobustness r = robustness(p, k);
  ASSERT_TRUE(r.stable);
  const double a1 = diskmargin(TransferFunction({2.0}, {1.0, 1.0, 0.0})).alpha;
  const double a2 = diskmargin(TransferFunction({3.0, 3.0}, {1.0, 2.0, 0.0})).alpha;
  EXPECT_NEAR(r.input_loop_at_a_time[0].alpha, a1, 1e-9);
  EXPECT_NEAR(r.input_loop_at_a_time[1].alpha, a2, 1e-9);
  EXPECT_NEAR(r.output_multiloop.margin.alpha, std::min(a1, a2), 1e-6);
  EXPECT_NEAR(r.input_multiloop.margin.alpha, std::min(a1, a2), 1e-6);
  // The coupling shows in the peaks instead: sigma_max(S_o) exceeds both loops' own |S|.
  EXPECT_GT(r.sensitivity_peak.value, 1.0 / a1);
}

TEST(Robustness, UnstableLoopReportsZeroMargins) {
  const LoopRobustness r = robustness(satellite(), static_gain(-Eigen::MatrixXd::Identity(2, 2)));
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.output_multiloop.margin.alpha, 0.0);
  EXPECT_EQ(r.input_loop_at_a_time[0].alpha, 0.0);
  EXPECT_TRUE(std::isinf(r.sensitivity_peak.value));
}

TEST(Robustness, DiscreteLoopMatchesItsSisoMargin) {
  const double ts = 0.1;
  const TransferFunction l({0.5}, {1.0, -1.0}, ts);
  const StateSpace p = tf2ss(l), k = tf2ss(TransferFunction::gain(1.0, ts));
  const LoopRobustness r = robustness(p, k);
  EXPECT_NEAR(r.output_multiloop.margin.alpha, 1.2, 1e-8);
  EXPECT_NEAR(*r.output_multiloop.margin.frequency, std::numbers::pi / ts, 1e-6);
  EXPECT_NEAR(r.output_loop_at_a_time[0].alpha, 1.2, 1e-10);
}

TEST(Minreal, TransferMatrixOfTheSatelliteLosesItsHiddenPoleCopies) {
  // Each of the four entries of C (sI - A)^-1 B has the poles +/-10j: realised entry by entry that
  // is 8 states, 6 of them hidden copies on the imaginary axis, which no feedback moves.
  const StateSpace p = satellite();
  std::vector<std::vector<TransferFunction>> g(2, std::vector<TransferFunction>(2, TransferFunction::gain(0.0)));
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      g[i][j] = TransferFunction({p.c(i, 0) * (j == 0 ? 1.0 : 0.0) + p.c(i, 1) * (j == 1 ? 1.0 : 0.0),
                                  p.c(i, 0) * (j == 0 ? 0.0 : 10.0) + p.c(i, 1) * (j == 0 ? -10.0 : 0.0)},
                                 {1.0, 0.0, 100.0});
  const StateSpace full = realize(g);
  EXPECT_EQ(full.order(), 8);
  EXPECT_FALSE(feedback_loop(full, static_gain(Eigen::MatrixXd::Identity(2, 2))).stable);
  const StateSpace m = minreal(full);
  EXPECT_EQ(m.order(), 2);
  for (double w : {0.0, 0.5, 3.0, 40.0}) EXPECT_NEAR((freqresp(m, w) - freqresp(p, w)).norm(), 0.0, 1e-9) << "w " << w;
  EXPECT_TRUE(feedback_loop(m, static_gain(Eigen::MatrixXd::Identity(2, 2))).stable);
}

TEST(Robustness, BadLoopsAreRefusedWithTheReason) {
  const StateSpace p = satellite();
  EXPECT_THROW(robustness(p, static_gain(Eigen::MatrixXd::Identity(3, 3))), std::invalid_argument);
  EXPECT_THROW(robustness(static_gain(Eigen::MatrixXd::Ones(2, 3)), static_gain(Eigen::MatrixXd::Ones(3, 2))), std::invalid_argument);
  EXPECT_THROW(robustness(p, tf2ss(TransferFunction::gain(1.0, 0.1))), std::invalid_argument);
  // I + D_P D_K singular: u = -y exactly cancels a unit feed-through.
  EXPECT_THROW(robustness(static_gain(Eigen::MatrixXd::Identity(1, 1)), static_gain(-Eigen::MatrixXd::Identity(1, 1))), std::domain_error);
  try {
    realize({{TransferFunction({1.0}, {1.0, 1.0}), TransferFunction({1.0}, {1.0, 1.0}, 0.1)}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(1, 2)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace microrov::lti
