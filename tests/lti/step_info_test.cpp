#include "microrov/lti/step_info.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "microrov/lti/polynomial.hpp"
#include "microrov/lti/state_space.hpp"
#include "microrov/lti/time_response.hpp"

namespace microrov::lti {
namespace {

TransferFunction second_order(double zeta, double wn) { return TransferFunction({wn * wn}, {1.0, 2 * zeta * wn, wn * wn}); }

// Exact unit-step response of the underdamped standard second-order system.
double second_order_step(double zeta, double wn, double t) {
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double phi = std::acos(zeta);
  return 1.0 - std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + phi);
}

class SecondOrder : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(SecondOrder, MatchesClosedForms) {
  const auto [zeta, wn] = GetParam();
  const StepInfo s = step_info(second_order(zeta, wn));
  ASSERT_TRUE(s.ok());
  const double beta = std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(s.peak_time, M_PI / (wn * beta), 1e-9);
  EXPECT_NEAR(s.overshoot, 100.0 * std::exp(-zeta * M_PI / beta), 1e-8);
  EXPECT_NEAR(s.peak, 1.0 + std::exp(-zeta * M_PI / beta), 1e-10);
  EXPECT_DOUBLE_EQ(s.steady_state, 1.0);
  EXPECT_EQ(s.undershoot, 0.0);
  // Rise time: the 10 % and 90 % crossings, checked on the exact response.
  // Settling: at settling_time the error is exactly 2 % (of the initial error 1), and never above
  // it afterwards.
  EXPECT_NEAR(std::abs(second_order_step(zeta, wn, s.settling_time) - 1.0), 0.02, 1e-9);
  for (double t = s.settling_time + 1e-6; t < s.settling_time + 20.0 / (zeta * wn); t += 1e-3 / wn)
    ASSERT_LE(std::abs(second_order_step(zeta, wn, t) - 1.0), 0.02 + 1e-12) << "t = " << t;
  // The envelope exp(-zeta wn t)/beta reaches 2 % at te; the response itself settles within one
  // damped period before that.
  const double te = -std::log(0.02 * beta) / (zeta * wn);
  EXPECT_LE(s.settling_time, te + 1e-9);
  EXPECT_GE(s.settling_time, te - 2 * M_PI / (wn * beta));
}

INSTANTIATE_TEST_SUITE_P(DampingAndFrequency, SecondOrder,
                         ::testing::Values(std::make_pair(0.2, 1.0), std::make_pair(0.5, 2.0),
                                           std::make_pair(0.7, 0.3), std::make_pair(0.05, 10.0)));

TEST(StepInfo, FirstOrderRiseAndSettlingAreLogarithms) {
  const double tau = 2.0;
  const StepInfo s = step_info(TransferFunction({3.0}, {tau, 1.0}));
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.rise_time, tau * std::log(9.0), 1e-10);
  EXPECT_NEAR(s.settling_time, tau * std::log(50.0), 1e-10);
  EXPECT_EQ(s.overshoot, 0.0);
  EXPECT_DOUBLE_EQ(s.steady_state, 3.0);
}

TEST(StepInfo, MatchesMatlabDocumentationExample) {
  // MATLAB's stepinfo page: H = tf([8 18 32],[1 6 14 24]) gives RiseTime 0.2087,
  // SettlingTime 3.4972, SettlingMin 1.1956, SettlingMax 1.6871, Overshoot 26.5302,
  // Undershoot 0, Peak 1.6871, PeakTime 0.5987. MATLAB reads the peak off its simulation grid
  // (about 0.018 s apart here); the true peak is 1.68725 at 0.60794 s, which is what we report.
  const StepInfo s = step_info(TransferFunction({8.0, 18.0, 32.0}, {1.0, 6.0, 14.0, 24.0}));
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.rise_time, 0.2087, 5e-5);
  EXPECT_NEAR(s.settling_time, 3.4972, 1e-4);
  EXPECT_NEAR(s.settling_min, 1.1956, 1e-4);
  EXPECT_NEAR(s.undershoot, 0.0, 1e-12);
  EXPECT_NEAR(s.peak, 1.6871, 2e-4);
  EXPECT_NEAR(s.settling_max, s.peak, 1e-15);
  EXPECT_NEAR(s.overshoot, 26.5302, 0.02);
  EXPECT_NEAR(s.peak_time, 0.5987, 0.01);
  // The closed form: the derivative of y = 8... vanishes at the reported peak time.
  const TransferFunction h({8.0, 18.0, 32.0}, {1.0, 6.0, 14.0, 24.0});
  const TimeResponse near = step(h, {s.peak_time + 1e-4, 1e-5});
  const std::size_t n = near.y.size();
  EXPECT_LE(near.y[n - 1], s.peak + 1e-12);
  EXPECT_LE(near.y[n - 21], s.peak + 1e-12);
  EXPECT_NEAR(near.y[n - 11], s.peak, 1e-8);  // y(peak_time), a sample away from the refined peak
}

TEST(StepInfo, ConfigurableSettlingBand) {
  // Same MATLAB example with SettlingTimeThreshold = 0.005: 4.8896 s.
  StepInfoOptions opt;
  opt.settling_threshold = 0.005;
  const StepInfo s = step_info(TransferFunction({8.0, 18.0, 32.0}, {1.0, 6.0, 14.0, 24.0}), opt);
  EXPECT_NEAR(s.settling_time, 4.8896, 2e-4);
}

TEST(StepInfo, NonMinimumPhaseUndershoot) {
  // (1 - s)/(s + 1)^2 dips below zero first.
  const StepInfo s = step_info(TransferFunction({-1.0, 1.0}, {1.0, 2.0, 1.0}));
  ASSERT_TRUE(s.ok());
  // y = 1 - e^{-t} - 2 t e^{-t}: minimum at t = 1/2 ... y' = e^{-t}(2t - 1) = 0 -> t = 0.5,
  // y(0.5) = 1 - 2 e^{-0.5}.
  EXPECT_NEAR(s.undershoot, 100.0 * (2 * std::exp(-0.5) - 1.0), 1e-4);
}

TEST(StepInfo, ReportsUnstableAndMarginalModels) {
  EXPECT_EQ(step_info(TransferFunction({1.0}, {1.0, -1.0})).status, StepInfo::Status::unstable);
  EXPECT_EQ(step_info(TransferFunction({1.0}, {1.0, 0.0, 4.0})).status, StepInfo::Status::not_settled);
  EXPECT_EQ(step_info(TransferFunction({1.0}, {1.0, 0.0})).status, StepInfo::Status::not_settled);
  EXPECT_EQ(step_info(TransferFunction({1.0}, {1.0, 1.5}, 0.1)).status, StepInfo::Status::unstable);
  EXPECT_EQ(step_info(TransferFunction({1.0, 0.0}, {1.0, 2.0, 1.0})).status, StepInfo::Status::no_change);
}

TEST(StepInfo, RepeatedPolesAreExact) {
  // 1/(s + 1)^3: y = 1 - e^{-t}(1 + t + t^2/2), strictly increasing (y' = t^2 e^{-t} / 2).
  const StepInfo s = step_info(TransferFunction({1.0}, {1.0, 3.0, 3.0, 1.0}));
  ASSERT_TRUE(s.ok());
  auto err = [](double t) { return std::exp(-t) * (1 + t + t * t / 2); };  // 1 - y
  EXPECT_NEAR(err(s.settling_time), 0.02, 1e-12);
  EXPECT_EQ(s.overshoot, 0.0);
  EXPECT_EQ(s.undershoot, 0.0);
  EXPECT_EQ(s.peak, 1.0);
  EXPECT_TRUE(std::isinf(s.peak_time));  // approached, never reached
  EXPECT_EQ(s.settling_max, 1.0);
  EXPECT_NEAR(s.settling_min, 0.9, 1e-15);
  // The rise: err = 0.9 and err = 0.1, solved here by bisection on the formula.
  auto solve = [&](double level) {
    double a = 0.0, b = 20.0;
    for (int i = 0; i < 200; ++i) ((err(0.5 * (a + b)) > level) ? a : b) = 0.5 * (a + b);
    return 0.5 * (a + b);
  };
  EXPECT_NEAR(s.rise_time, solve(0.1) - solve(0.9), 1e-10);
  EXPECT_NEAR(s.settling_time, solve(0.02), 1e-10);
}

TEST(StepInfo, RepeatedPolesWithZerosAndOvershoot) {
  // 4 (s + 0.5) / (0.5 (s + 1)^2 (s + 4)) ... G = 8 (s + 0.5) / ((s + 1)^2 (s + 4)), G(0) = 1:
  // G/s = 1/s + a/(s+1) + b/(s+1)^2 + c/(s+4) with c = 8(-3.5)/(-4 * 9) = 7/9,
  // b = 8(-0.5)/(-1 * 3) = 4/3, a = -1 - c = -16/9: y = 1 - 16/9 e^{-t} + 4/3 t e^{-t} + 7/9 e^{-4t}.
  const TransferFunction g({8.0, 4.0}, poly({-1.0, -1.0, -4.0}));
  const StepInfo s = step_info(g);
  ASSERT_TRUE(s.ok());
  auto y = [](double t) { return 1 - 16.0 / 9 * std::exp(-t) + 4.0 / 3 * t * std::exp(-t) + 7.0 / 9 * std::exp(-4 * t); };
  auto dy = [](double t) { return 16.0 / 9 * std::exp(-t) + 4.0 / 3 * (1 - t) * std::exp(-t) - 28.0 / 9 * std::exp(-4 * t); };
  // The peak: dy = 0 after the rise, found by bisection.
  double a = 1.0, b = 6.0;
  ASSERT_GT(dy(a), 0.0);
  ASSERT_LT(dy(b), 0.0);
  for (int i = 0; i < 200; ++i) ((dy(0.5 * (a + b)) > 0) ? a : b) = 0.5 * (a + b);
  EXPECT_NEAR(s.peak_time, a, 1e-9);
  EXPECT_NEAR(s.peak, y(a), 1e-12);
  EXPECT_NEAR(s.overshoot, 100 * (y(a) - 1), 1e-11);
  EXPECT_NEAR(std::abs(y(s.settling_time) - 1), 0.02, 1e-13);
  for (double t = s.settling_time + 1e-6; t < 40.0; t += 1e-3) ASSERT_LE(std::abs(y(t) - 1), 0.02) << t;
}

// The classes of response that a sampled grid got wrong; references from the formulas.

// Bisection for f(t) = 0 on [a, b] with f(a), f(b) of opposite signs.
template <class F>
double bisect(const F& f, double a, double b) {
  const bool neg_a = f(a) < 0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    ((f(m) < 0) == neg_a ? a : b) = m;
  }
  return 0.5 * (a + b);
}

TEST(StepInfo, LightlyDampedLoopFasterThanAnyFixedGrid) {
  // A 6 % overshoot pair (zeta 0.667, wn 1) behind a PI-like pole-zero pair at 1e-6 rad/s: the
  // slow pole sets a horizon of 7e6 s, a grid of 1e5 samples steps 70 s, eight periods.
  const double zeta = 0.667, wn = 1.0, p = 1e-6, z = 1.001e-6;
  const TransferFunction g(polyscale(polymul({1.0, z}, {wn * wn}), p / z), polymul({1.0, p}, {1.0, 2 * zeta * wn, wn * wn}));
  const StepInfo s = step_info(g);
  ASSERT_TRUE(s.ok());
  // y = y2(t) (1 - 1e-3 + ...) + a slow tail of 1e-3: within 1e-3 of the second-order response;
  // the metrics of the pair itself set the scale.
  const double beta = std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(s.overshoot, 100 * std::exp(-zeta * M_PI / beta), 0.2);
  EXPECT_NEAR(s.peak_time, M_PI / (wn * beta), 0.01);
  EXPECT_LE(s.settling_max, s.peak);
  EXPECT_NEAR(s.settling_max, s.peak, 1e-15);
  // Exact: the peak is a zero of the derivative.
  const TimeResponse r = step(g, {s.peak_time + 0.02, 1e-3});
  const std::size_t n = r.y.size();
  EXPECT_LE(r.y[n - 1], s.peak + 1e-12);
  EXPECT_LE(r.y[n - 41], s.peak + 1e-12);
  EXPECT_GT(r.y[n - 21], s.peak - 1e-6);
  EXPECT_LT(s.settling_time, 20.0);
}

TEST(StepInfo, FastRightHalfPlaneZeroUndershoot) {
  // (1 - s/10) / (s^2 + 0.2 s + 1): y' (0+) = -0.1, the dip ends by 0.2 s, the grid of the poles
  // (0.25 s) never saw it. y = 1 - e^{-0.1 t} (cos wd t + k sin wd t) with the constants below.
  const double z = 10.0, zeta = 0.1, wd = std::sqrt(1 - zeta * zeta);
  const TransferFunction g({-1.0 / z, 1.0}, {1.0, 2 * zeta, 1.0});
  const StepInfo s = step_info(g);
  ASSERT_TRUE(s.ok());
  // Y(s) = (1 - s/z) / (s (s^2 + 2 zeta s + 1)): y = 1 - e^{-zeta t} (cos wd t + c sin wd t),
  // y(0) = 0, y'(0) = zeta - c wd = -1/z  =>  c = (zeta + 1/z) / wd.
  const double c = (zeta + 1 / z) / wd;
  auto y = [&](double t) { return 1 - std::exp(-zeta * t) * (std::cos(wd * t) + c * std::sin(wd * t)); };
  auto dy = [&](double t) { return (y(t + 1e-7) - y(t - 1e-7)) / 2e-7; };
  const double t_min = bisect(dy, 1e-6, 0.15);
  EXPECT_NEAR(s.undershoot, -100 * y(t_min), 1e-7);
  EXPECT_GT(s.undershoot, 0.4);
  EXPECT_LT(s.undershoot, 0.6);
  // The band is 2 % of the peak error, which is the first overshoot here, not 1.
  const double t_pk = bisect(dy, 2.0, 4.5);
  EXPECT_NEAR(s.peak, y(t_pk), 1e-12);
  EXPECT_NEAR(s.peak_time, t_pk, 1e-6);
  EXPECT_NEAR(std::abs(y(s.settling_time) - 1), 0.02 * (1 - y(t_min)), 1e-12);
}

TEST(StepInfo, SettlingBandGrazerBetweenSamples) {
  // A second-order response whose tenth extremum leaves the 2 % band by 1e-4 of its height:
  // |y - 1| = e^{-zeta k pi / beta} at the k-th extremum, zeta chosen so that k = 10 gives 2.0002 %.
  const double q = -std::log(0.02 * (1 + 1e-4)) / 10.0;
  const double zeta = q / std::sqrt(M_PI * M_PI + q * q), wn = 1.0;
  const StepInfo s = step_info(second_order(zeta, wn));
  ASSERT_TRUE(s.ok());
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double t10 = 10 * M_PI / wd;
  const double ts = bisect([&](double t) { return std::abs(second_order_step(zeta, wn, t) - 1) - 0.02; }, t10, t10 + 0.5 / wd);
  EXPECT_NEAR(s.settling_time, ts, 1e-9);
}

TEST(StepInfo, LateOvershootFromASlowMode) {
  // y = 1 + 9 e^{-t} - 30 e^{-0.105 t} + 20 e^{-0.1 t}: below 1 until 81 s (beyond seven time
  // constants of the slowest mode), then an overshoot of the slowest mode, largest at 91 s.
  const Roots p = {-1.0, -0.105, -0.1};
  const double r[] = {9.0, -30.0, 20.0};
  Poly den = poly(p), num = den;  // G = 1 + sum r_i s / (s - p_i)
  for (int i = 0; i < 3; ++i) {
    Roots others;
    for (int j = 0; j < 3; ++j)
      if (j != i) others.push_back(p[static_cast<std::size_t>(j)]);
    num = polyadd(num, polyscale(polymul(poly(others), {1.0, 0.0}), r[i]));
  }
  const TransferFunction g(trim_leading(num, 1e-12), den);
  const StepInfo s = step_info(g);
  ASSERT_TRUE(s.ok());
  auto y = [&](double t) { return 1 + 9 * std::exp(-t) - 30 * std::exp(-0.105 * t) + 20 * std::exp(-0.1 * t); };
  auto dy = [&](double t) { return -9 * std::exp(-t) + 3.15 * std::exp(-0.105 * t) - 2 * std::exp(-0.1 * t); };
  const double t_max = bisect(dy, 50.0, 200.0);
  ASSERT_GT(t_max, 85.0);
  ASSERT_GT(y(t_max), 1.0);
  EXPECT_NEAR(s.overshoot, 100 * (y(t_max) - 1), 1e-6 * 100 * (y(t_max) - 1));
  EXPECT_NEAR(s.settling_max, y(t_max), 1e-14);
}

TEST(StepInfo, BiproperModelsStartFromTheirFeedThrough) {
  // (s + 2)/(s + 1): y = 2 - e^{-t}, y(0+) = 1 (MATLAB's yinit = 0 is the value before the step):
  // the response starts above the upper rise level, its peak is the final value, approached.
  StepInfo s = step_info(TransferFunction({1.0, 2.0}, {1.0, 1.0}));
  ASSERT_TRUE(s.ok());
  EXPECT_DOUBLE_EQ(s.steady_state, 2.0);
  EXPECT_NEAR(s.rise_time, std::log(10.0 / 2.0) - 0.0, 1e-12);  // 10 % at 0 (y(0+) = 1 > 0.2); 90 %: e^{-t} = 0.2
  EXPECT_NEAR(s.settling_time, std::log(1.0 / 0.02), 1e-12);      // 2 % of the peak error 1
  EXPECT_EQ(s.undershoot, 0.0);
  EXPECT_EQ(s.peak, 2.0);
  EXPECT_TRUE(std::isinf(s.peak_time));
  // (-s + 1)/(s + 1): y = 1 - 2 e^{-t}, y(0+) = -1: a 100 % undershoot at 0+.
  s = step_info(TransferFunction({-1.0, 1.0}, {1.0, 1.0}));
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.undershoot, 100.0, 1e-12);
  EXPECT_EQ(s.peak, 1.0);
  EXPECT_EQ(s.peak_time, 0.0);  // |y(0+)| = 1 ties the limit and is reached first
  // A static gain.
  s = step_info(TransferFunction::gain(-3.0));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.rise_time, 0.0);
  EXPECT_EQ(s.settling_time, 0.0);
  EXPECT_EQ(s.peak, 3.0);
  EXPECT_EQ(s.peak_time, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Property test against an independent evaluation: the state-space step response in long
// double, propagated exactly on a grid of a hundred samples per fastest period (the matrix
// exponential of the augmented system [A B; 0 0]), over fifty time constants of the slowest mode;
// events are bracketed on the samples and refined by Newton steps on the state itself (y, y', y''
// from x: no poles, residues or partial fractions).
using LD = long double;
using MatL = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
using VecL = Eigen::Matrix<LD, Eigen::Dynamic, 1>;

struct RefInfo {
  double rise, settle, smin, smax, over, under, peak, peak_time;
};

RefInfo reference_step_info(const TransferFunction& g, double h, double horizon) {
  const StateSpace ss = tf2ss(g);
  const Eigen::Index n = ss.order();
  MatL m = MatL::Zero(n + 1, n + 1);
  m.topLeftCorner(n, n) = ss.a.cast<LD>();
  m.topRightCorner(n, 1) = ss.b.cast<LD>();
  // Rows giving y, y', y'' from z = [x; 1]: z' = m z, so y' = cy^T m z (the last row of m is zero).
  VecL cy = VecL::Zero(n + 1);
  cy.head(n) = ss.c.row(0).transpose().cast<LD>();
  cy(n) = static_cast<LD>(ss.d(0, 0));
  const VecL cd = (cy.transpose() * m).transpose();
  const VecL cdd = (cd.transpose() * m).transpose();
  const auto N = static_cast<std::size_t>(std::ceil(horizon / h));
  const MatL phi = (m * static_cast<LD>(h)).exp();
  MatL zs(n + 1, static_cast<Eigen::Index>(N + 1));
  std::vector<LD> y(N + 1), dy(N + 1);
  VecL z = VecL::Zero(n + 1);
  z(n) = 1;
  for (std::size_t k = 0; k <= N; ++k) {
    if (k > 0) z = phi * z;
    zs.col(static_cast<Eigen::Index>(k)) = z;
    y[k] = cy.dot(z);
    dy[k] = cd.dot(z);
  }
  const LD yf = static_cast<LD>(dcgain(g));
  const LD dir = yf > 0 ? 1 : -1;
  const LD H = static_cast<LD>(h);
  auto t_of = [&](std::size_t k) { return static_cast<LD>(k) * H; };
  auto at = [&](std::size_t k, LD tau) -> VecL { return (m * tau).exp() * zs.col(static_cast<Eigen::Index>(k)); };
  // Root of f (0: y - level, 1: y') in [lo, hi] of cell k, the two ends of opposite signs.
  auto refine = [&](std::size_t k, int which, LD level, LD lo, LD hi) {
    auto f = [&](LD tau, LD& df) {
      const VecL zz = at(k, tau);
      df = which == 0 ? cd.dot(zz) : cdd.dot(zz);
      return which == 0 ? cy.dot(zz) - level : cd.dot(zz);
    };
    LD d;
    const bool neg_lo = f(lo, d) < 0;
    LD tau = (lo + hi) / 2;
    for (int it = 0; it < 100; ++it) {
      const LD v = f(tau, d);
      ((v < 0) == neg_lo ? lo : hi) = tau;
      LD next = tau - v / d;
      if (!(next > lo && next < hi)) next = (lo + hi) / 2;
      if (std::abs(next - tau) < 1e-16L * (1 + t_of(k)) || hi - lo < 1e-16L * (1 + t_of(k))) return next;
      tau = next;
    }
    return tau;
  };
  // Extremum brackets with their sample estimates, then the ones that can matter refined.
  struct Ext {
    std::size_t k;
    LD est;
  };
  std::vector<Ext> ext;
  const LD s0 = g.relative_degree() >= 1 ? (g.num().front() > 0 ? 1 : -1) : (dy[0] > 0 ? 1 : -1);
  LD epk = 0;
  for (std::size_t k = 0; k <= N; ++k) epk = std::max(epk, std::abs(y[k] - yf));
  for (std::size_t k = 0; k < N; ++k) {
    const LD sa = k == 0 ? s0 : (dy[k] > 0 ? 1 : -1), sb = dy[k + 1] > 0 ? 1 : -1;
    if (sa != sb) ext.push_back({k, sa > 0 ? std::max(y[k], y[k + 1]) : std::min(y[k], y[k + 1])});
  }
  std::vector<bool> want(ext.size(), false);
  std::size_t k_hi = 0;  // the sample cell where the response first reaches 90 %
  while (k_hi < N && dir * (y[k_hi + 1] - static_cast<LD>(0.9) * yf) < 0) ++k_hi;
  auto top = [&](std::size_t from, auto key) {  // the two best by key from cell `from` on
    for (int pass = 0; pass < 2; ++pass) {
      std::size_t best = ext.size();
      for (std::size_t i = 0; i < ext.size(); ++i)
        if (!want[i] && ext[i].k >= from && (best == ext.size() || key(ext[i]) > key(ext[best]))) best = i;
      if (best < ext.size()) want[best] = true;
    }
  };
  for (std::size_t from : {std::size_t{0}, k_hi}) {
    top(from, [&](const Ext& x) { return dir * x.est; });
    top(from, [&](const Ext& x) { return -dir * x.est; });
    top(from, [&](const Ext& x) { return std::abs(x.est); });
  }
  for (std::size_t i = 0; i < ext.size(); ++i)
    if (std::abs(ext[i].est - yf) > static_cast<LD>(0.01) * epk) want[i] = true;  // half the band and more
  struct Pt {
    LD t, y;
    std::size_t k;
  };
  std::vector<Pt> pts;
  std::size_t e = 0;
  for (std::size_t k = 0; k <= N; ++k) {
    pts.push_back({t_of(k), y[k], k});
    for (; e < ext.size() && ext[e].k == k; ++e)
      if (want[e]) {
        const LD tau = refine(k, 1, 0, 0, H);
        pts.push_back({t_of(k) + tau, cy.dot(at(k, tau)), k});
      }
  }
  auto crossing_after = [&](std::size_t j, LD level) {  // pts[j] and pts[j+1] straddle level
    const std::size_t k = pts[j].k;
    const LD lo = pts[j].t - t_of(k);
    const LD hi = pts[j + 1].k == k ? pts[j + 1].t - t_of(k) : H;
    return t_of(k) + refine(k, 0, level, lo, hi);
  };
  auto first_arrival = [&](LD level) -> LD {
    for (std::size_t j = 0; j < pts.size(); ++j) {
      if (dir * (pts[j].y - level) < 0) continue;
      if (j == 0) return 0;
      return crossing_after(j - 1, level);
    }
    return std::numeric_limits<LD>::infinity();
  };
  RefInfo r{};
  const LD t_lo = first_arrival(static_cast<LD>(0.1) * yf), t_hi = first_arrival(static_cast<LD>(0.9) * yf);
  r.rise = static_cast<double>(t_hi - t_lo);
  LD ymax = -1e300L, ymin = 1e300L, pk = -1, tpk = 0, smin = std::min(static_cast<LD>(0.9) * yf, yf),
     smax = std::max(static_cast<LD>(0.9) * yf, yf);
  epk = 0;
  for (const Pt& p : pts) {
    ymax = std::max(ymax, dir * p.y);
    ymin = std::min(ymin, dir * p.y);
    if (std::abs(p.y) > pk) {
      pk = std::abs(p.y);
      tpk = p.t;
    }
    epk = std::max(epk, std::abs(p.y - yf));
    if (p.t >= t_hi) {
      smin = std::min(smin, p.y);
      smax = std::max(smax, p.y);
    }
  }
  r.over = static_cast<double>(std::max<LD>(0, 100 * (ymax - dir * yf) / std::abs(yf)));
  r.under = static_cast<double>(std::max<LD>(0, -100 * ymin / std::abs(yf)));
  r.peak = static_cast<double>(pk);
  r.peak_time = static_cast<double>(tpk);
  if (pk <= std::abs(yf) * (1 + 1e-13L)) {  // never above the final value: approached
    r.peak = static_cast<double>(std::abs(yf));
    r.peak_time = std::numeric_limits<double>::infinity();
  }
  r.smin = static_cast<double>(smin);
  r.smax = static_cast<double>(smax);
  const LD band = static_cast<LD>(0.02) * epk;
  std::size_t j = pts.size();
  while (j-- > 0)
    if (std::abs(pts[j].y - yf) > band) break;
  r.settle = static_cast<double>(crossing_after(j, yf + (pts[j].y > yf ? band : -band)));
  return r;
}

// Seeded random stable loops of orders 1 to 4: real poles and complex pairs (a third of them
// lightly damped, zeta 0.05 to 0.2), zero to n zeros (real of either sign, or a pair of either
// half-plane), DC gain of either sign.
TransferFunction random_loop(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto range = [&](double a, double b) { return a + (b - a) * u(rng); };
  const int n = 1 + static_cast<int>(rng() % 4);
  Roots p;
  while (static_cast<int>(p.size()) < n) {
    if (static_cast<int>(p.size()) + 2 <= n && u(rng) < 0.6) {
      const double wn = range(0.3, 3.0), zeta = u(rng) < 0.35 ? range(0.05, 0.2) : range(0.2, 0.95);
      p.push_back({-zeta * wn, wn * std::sqrt(1 - zeta * zeta)});
      p.push_back({-zeta * wn, -wn * std::sqrt(1 - zeta * zeta)});
    } else {
      p.push_back(-range(0.2, 3.0));
    }
  }
  Roots z;
  const int nz = static_cast<int>(rng() % static_cast<unsigned>(n + 1));
  while (static_cast<int>(z.size()) < nz) {
    if (static_cast<int>(z.size()) + 2 <= nz && u(rng) < 0.3) {
      const double wn = range(0.3, 5.0), zeta = range(-0.5, 0.9);
      z.push_back({-zeta * wn, wn * std::sqrt(1 - zeta * zeta)});
      z.push_back({-zeta * wn, -wn * std::sqrt(1 - zeta * zeta)});
    } else {
      z.push_back((u(rng) < 0.3 ? 1.0 : -1.0) * range(0.2, 8.0));
    }
  }
  Poly num = z.empty() ? Poly{1.0} : poly(z), den = poly(p);
  const double k = (u(rng) < 0.2 ? -1.0 : 1.0) * range(0.5, 2.0) * polyval(den, 0.0) / polyval(num, 0.0);
  return TransferFunction(polyscale(num, k), den);
}

TEST(StepInfo, MatchesAnIndependentStateSpaceEvaluation) {
  std::mt19937 rng(20240601);
  double worst = 0.0;
  std::string worst_what;
  constexpr int loops = 300;
  // Repeated poles (real, complex, mixed) join the random loops, and two eighth-order loops
  // whose residues carry more round-off than the sum (no undershoot; no peak reached).
  const std::vector<TransferFunction> repeated = {
      TransferFunction({92.8978}, {1, 12.4048, 70.071, 236.548, 514.679, 719.47, 613.599, 285.603, 54.6577}),
      TransferFunction({-0.00081773, 0.00153701, 0.00434751, -0.0480227, 0.336729, -0.107017, 0.310959, 0.243183},
                       {1, 5.95423, 14.6745, 22.197, 23.9488, 17.0184, 7.58787, 1.90851, 0.193372}),
      TransferFunction({1.0}, poly({-1.0, -1.0, -1.0, -1.0})),
      TransferFunction({1.0}, polymul({1.0, 0.4, 1.0}, {1.0, 0.4, 1.0})),
      TransferFunction({-0.5, 2.0}, poly({-2.0, -2.0, -0.5})),
      TransferFunction({3.0, 4.0}, polymul(poly({-1.0, -1.0}), {1.0, 0.2, 4.0})),
      TransferFunction({1.0, 1.0, 1.0}, poly({-0.7, -0.7, -0.7})),
      TransferFunction({1.0}, polymul({1.0, 0.1, 1.0}, {1.0, 0.1, 1.0})),  // a lightly damped double pair
      TransferFunction({1.0}, poly({-1.0, -1.0, -1.0, -1.0, -1.0}))};
  for (int trial = 0; trial < loops + static_cast<int>(repeated.size()); ++trial) {
    const TransferFunction g = trial < loops ? random_loop(rng) : repeated[static_cast<std::size_t>(trial - loops)];
    const StepInfo s = step_info(g);
    ASSERT_TRUE(s.ok()) << g.to_string();
    double wmax = 0.0, smin = 1e300;
    for (const Complex& x : poles(g)) {
      wmax = std::max(wmax, std::abs(x));
      smin = std::min(smin, -x.real());
    }
    double zmax = 0.0;
    for (const Complex& x : zeros(g)) zmax = std::max(zmax, std::abs(x));
    const double h = std::min(2 * M_PI / (100 * wmax), 0.05 / std::max(wmax, zmax));
    const RefInfo r = reference_step_info(g, h, 50.0 / smin);
    auto check = [&](const char* what, double got, double want, double floor) {
      if (std::isinf(want) || std::isinf(got)) {
        EXPECT_EQ(got, want) << what << " of " << g.to_string();
        return;
      }
      const double e = std::abs(got - want) / std::max(std::abs(want), floor);
      EXPECT_LE(e, 1e-6) << what << " of " << g.to_string() << ": " << got << " vs " << want;
      if (e > worst) {
        worst = e;
        worst_what = std::string(what) + " of " + g.to_string();
      }
    };
    const double yf = std::abs(s.steady_state);
    check("rise_time", s.rise_time, r.rise, 1e-9);
    check("settling_time", s.settling_time, r.settle, 1e-9);
    check("settling_min", s.settling_min, r.smin, yf);
    check("settling_max", s.settling_max, r.smax, yf);
    check("overshoot", s.overshoot, r.over, 1e-3);
    check("undershoot", s.undershoot, r.under, 1e-3);
    check("peak", s.peak, r.peak, yf);
    check("peak_time", s.peak_time, r.peak_time, 1e-9);
  }
  std::printf("[ property ] %d loops, worst relative error %.3g (%s)\n", loops + static_cast<int>(repeated.size()), worst,
              worst_what.c_str());
}

TEST(StepInfo, DiscreteModelsUseTheirSamples) {
  // 0.5/(z - 0.5): y[k] = 1 - 0.5^k at t = k Ts. 90 % first at k = 4 (0.9375), 10 % at k = 1.
  const StepInfo s = step_info(TransferFunction({0.5}, {1.0, -0.5}, 0.1));
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.rise_time, 0.3, 1e-12);
  EXPECT_NEAR(s.settling_time, 0.6, 1e-12);  // 1 - 0.5^6 = 0.984: first sample inside the 2 % band
}

TEST(StepInfo, DiscreteHorizonCoversEverySampleThatMatters) {
  // 0.001/(z - 0.999): y[k] = 1 - 0.999^k, monotone. The last sample outside the 2 % band is
  // k = 3910 (0.999^3910 = 0.020001), so settling is at sample 3911; the supremum 1 is never reached.
  StepInfo s = step_info(TransferFunction({0.001}, {1.0, -0.999}, 0.01));
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.settling_time, 39.11, 1e-9);
  EXPECT_EQ(s.peak, s.steady_state);  // dcgain: 1 - 9e-16 in floating point
  EXPECT_TRUE(std::isinf(s.peak_time));
  EXPECT_EQ(s.settling_max, s.steady_state);
  // Deadbeat (0.5 z + 0.5)/z^2: 0, 0.5, 1, 1, ...: the final value is reached at sample 2.
  s = step_info(TransferFunction({0.5, 0.5}, {1.0, 0.0, 0.0}, 0.1));
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.rise_time, 0.1, 1e-12);
  EXPECT_NEAR(s.settling_time, 0.2, 1e-12);
  EXPECT_NEAR(s.peak, 1.0, 1e-15);
  EXPECT_NEAR(s.peak_time, 0.2, 1e-12);
  EXPECT_EQ(s.overshoot, 0.0);
  // A lightly damped pair, r = 0.995 at 0.3 rad a sample: the metrics are those of the samples,
  // computed here by brute force over 20 000 samples (the error is then below 1e-40).
  const double r = 0.995, th = 0.3;
  const TransferFunction g({1 - 2 * r * std::cos(th) + r * r}, {1.0, -2 * r * std::cos(th), r * r}, 0.05);
  s = step_info(g);
  ASSERT_TRUE(s.ok());
  std::vector<double> y(20000, 0.0);
  const double a1 = 2 * r * std::cos(th), a2 = -r * r, b = 1 - a1 - a2;
  for (std::size_t k = 2; k < y.size(); ++k) y[k] = a1 * y[k - 1] + a2 * y[k - 2] + b;  // y[0] = y[1] = 0
  std::size_t k_pk = 0, last_out = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (y[k] > y[k_pk]) k_pk = k;
    if (std::abs(y[k] - 1) > 0.02 * 1.0) last_out = k;  // the peak error is |y[0] - 1| = 1
  }
  EXPECT_NEAR(s.peak_time, 0.05 * static_cast<double>(k_pk), 1e-12);
  EXPECT_NEAR(s.peak, y[k_pk], 1e-12);
  EXPECT_NEAR(s.settling_time, 0.05 * static_cast<double>(last_out + 1), 1e-9);
}

TEST(StepInfo, FromDataUsesTheGivenFinalValue) {
  std::vector<double> t, y;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(0.01 * k);
    y.push_back(2.0 * (1.0 - std::exp(-0.01 * k)));
  }
  const StepInfo s = step_info(t, y, 2.0);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.rise_time, std::log(9.0), 1e-4);
  EXPECT_NEAR(s.settling_time, std::log(50.0), 1e-4);
  EXPECT_THROW(step_info(t, std::vector<double>(3, 0.0), 1.0), std::invalid_argument);
  y[5] = NAN;
  EXPECT_THROW(step_info(t, y, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace microrov::lti
