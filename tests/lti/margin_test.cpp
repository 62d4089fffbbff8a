#include "microrov/lti/margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "microrov/lti/discretize.hpp"
#include "microrov/lti/frequency_response.hpp"
#include "microrov/lti/interconnect.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::lti {
namespace {

constexpr double deg = 180.0 / M_PI;

TEST(Margin, ThirdOrderLagHasClosedFormMargins) {
  // L = k/(s + 1)^3: each pole gives -60 deg at w = sqrt(3), where |L| = k/8, so GM = 8/k.
  // |L| = 1 at w = sqrt(k^(2/3) - 1), PM = 180 - 3 atan(w).
  const double k = 4.0;
  const Margins m = margin(TransferFunction({k}, {1.0, 3.0, 3.0, 1.0}));
  ASSERT_TRUE(m.wcg.has_value());
  ASSERT_TRUE(m.wcp.has_value());
  EXPECT_NEAR(*m.wcg, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(m.gain_margin, 8.0 / k, 1e-12);
  EXPECT_NEAR(m.gain_margin_db, 20.0 * std::log10(8.0 / k), 1e-10);
  const double wc = std::sqrt(std::pow(k, 2.0 / 3.0) - 1.0);
  EXPECT_NEAR(*m.wcp, wc, 1e-12);
  EXPECT_NEAR(m.phase_margin_deg, 180.0 - 3.0 * std::atan(wc) * deg, 1e-9);
  EXPECT_TRUE(m.closed_loop_stable);
}

TEST(Margin, UnstableLoopHasNegativeMargins) {
  // k = 10 > 8: closed loop unstable, GM < 0 dB and PM < 0.
  const Margins m = margin(TransferFunction({10.0}, {1.0, 3.0, 3.0, 1.0}));
  EXPECT_LT(m.gain_margin_db, 0.0);
  EXPECT_LT(m.phase_margin_deg, 0.0);
  EXPECT_FALSE(m.closed_loop_stable);
}

TEST(Margin, TypeOneLoopHasInfiniteGainMargin) {
  // L = k/(s (s + 1)): the phase tends to -180 but never crosses it. |L| = 1 where
  // w^2 (w^2 + 1) = k^2, PM = 90 - atan(w).
  const double k = 2.0;
  const Margins m = margin(TransferFunction({k}, {1.0, 1.0, 0.0}));
  EXPECT_TRUE(std::isinf(m.gain_margin_db));
  EXPECT_FALSE(m.wcg.has_value());
  const double wc = std::sqrt((-1.0 + std::sqrt(1.0 + 4.0 * k * k)) / 2.0);
  ASSERT_TRUE(m.wcp.has_value());
  EXPECT_NEAR(*m.wcp, wc, 1e-12);
  EXPECT_NEAR(m.phase_margin_deg, 90.0 - std::atan(wc) * deg, 1e-9);
}

TEST(Margin, LoopWithoutGainCrossoverHasInfinitePhaseMargin) {
  const Margins m = margin(TransferFunction({0.5}, {1.0, 1.0}));
  EXPECT_TRUE(std::isinf(m.phase_margin_deg));
  EXPECT_FALSE(m.wcp.has_value());
  EXPECT_TRUE(std::isinf(m.gain_margin));
}

TEST(Margin, NegativeDcGainIsAPhaseCrossoverAtZero) {
  // L = -0.5/(s + 1): L(0) = -0.5 is on the negative real axis, GM = 2 at w = 0.
  const Margins m = margin(TransferFunction({-0.5}, {1.0, 1.0}));
  ASSERT_TRUE(m.wcg.has_value());
  EXPECT_EQ(*m.wcg, 0.0);
  EXPECT_NEAR(m.gain_margin, 2.0, 1e-12);
}

TEST(Margin, ListsEveryCrossingOfAConditionallyStableLoop) {
  // L = k (s + 1)^2 / s^3 crosses -180 deg once at w = 1 (each zero +45, integrators -270).
  // Phase = -270 + 2 atan(w): -180 at w = 1 where |L| = 2k, so GM = 1/(2k) (gain reduction margin).
  const double k = 0.2;
  const Margins m = margin(TransferFunction({k, 2 * k, k}, {1.0, 0.0, 0.0, 0.0}));
  ASSERT_EQ(m.gain_margins.size(), 1u);
  EXPECT_NEAR(m.gain_margins[0].w, 1.0, 1e-12);
  EXPECT_NEAR(m.gain_margins[0].gain, 1.0 / (2 * k), 1e-12);
  // Phase wraps beyond -180: the phase margin must be reported in (-180, 180].
  for (const PhaseMargin& p : m.phase_margins) {
    EXPECT_GT(p.phase_deg, -180.0);
    EXPECT_LE(p.phase_deg, 180.0);
    const Complex l = TransferFunction({k, 2 * k, k}, {1.0, 0.0, 0.0, 0.0})(Complex(0.0, p.w));
    EXPECT_NEAR(std::abs(l), 1.0, 1e-9);
  }
}

TEST(Margin, MarginsAgreeWithABodeSweep) {
  // Independent check: the gain crossover of a lightly damped loop located on a dense grid.
  const TransferFunction l({2.0, 1.0}, {1.0, 0.3, 4.0, 0.0});
  const Margins m = margin(l);
  const Bode b = bode(l, logspace(-2, 2, 200001));
  std::size_t crossings = 0;
  for (std::size_t i = 1; i < b.w.size(); ++i) {
    if ((b.magnitude[i - 1] - 1.0) * (b.magnitude[i] - 1.0) <= 0.0) ++crossings;
  }
  EXPECT_EQ(m.phase_margins.size(), crossings);
}

TEST(Margin, DiscreteFirstOrderLoopHasClosedFormMargins) {
  // L(z) = K/(z - 0.5): phase crossover at z = -1 (w = pi/T) where L = -K/1.5, GM = 1.5/K;
  // |e^{j th} - 0.5| = K at cos th = 1.25 - K^2, PM = 180 - arg(e^{j th} - 0.5).
  const double ts = 0.1, k = 0.8;
  const Margins m = margin(TransferFunction({k}, {1.0, -0.5}, ts));
  ASSERT_TRUE(m.wcg.has_value());
  EXPECT_NEAR(*m.wcg, M_PI / ts, 1e-9);
  EXPECT_NEAR(m.gain_margin, 1.5 / k, 1e-12);
  const double th = std::acos(1.25 - k * k);
  ASSERT_TRUE(m.wcp.has_value());
  EXPECT_NEAR(*m.wcp, th / ts, 1e-9);
  EXPECT_NEAR(m.phase_margin_deg, 180.0 - std::arg(std::polar(1.0, th) - 0.5) * deg, 1e-9);
}

TEST(Margin, DiscretisedLoopApproachesTheContinuousMargins) {
  const TransferFunction lc({4.0}, {1.0, 3.0, 3.0, 1.0});
  const Margins mc = margin(lc);
  const Margins md = margin(c2d(lc, 1e-3));
  // The zero-order hold adds a delay of T/2: phase lag w T / 2 at the crossover.
  EXPECT_NEAR(*md.wcp, *mc.wcp, 1e-3);
  EXPECT_NEAR(md.phase_margin_deg, mc.phase_margin_deg - *mc.wcp * 1e-3 / 2 * deg, 1e-2);
  EXPECT_NEAR(md.gain_margin_db, mc.gain_margin_db, 0.02);
}

// Reference crossings of a discrete loop: L(e^{jwTs}) from its own coefficients in long double
// (11 bits more than double), on a log grid from 1e-9 of the Nyquist frequency up to it, each sign
// change of ln|L| and of Im L bisected to the end.
struct ReferenceCrossings {
  std::vector<std::pair<long double, long double>> gain;   // (w, gain margin dB)
  std::vector<std::pair<long double, long double>> phase;  // (w, phase margin deg)
};

ReferenceCrossings reference_crossings(const TransferFunction& l) {
  using Cld = std::complex<long double>;
  auto poly_at = [](const Poly& p, Cld z) {
    Cld acc = 0.0L;
    for (double c : p) acc = acc * z + static_cast<long double>(c);
    return acc;
  };
  const long double ts = l.ts(), nyquist = M_PIl / ts;
  auto at = [&](long double w) {
    const Cld z = std::polar(1.0L, w * ts);
    return poly_at(l.num(), z) / poly_at(l.den(), z);
  };
  auto log_gain = [&](long double w) { return std::log(std::abs(at(w))); };
  auto imag = [&](long double w) { return at(w).imag(); };
  auto bisect = [](auto f, long double a, long double b) {
    const bool fa = f(a) > 0.0L;
    for (int it = 0; it < 120; ++it) {
      const long double m = 0.5L * (a + b);
      (f(m) > 0.0L) == fa ? a = m : b = m;
    }
    return 0.5L * (a + b);
  };
  ReferenceCrossings r;
  const int n = 100000;
  const long double lo = 1e-9L * nyquist;
  long double w0 = lo, g0 = log_gain(lo), i0 = imag(lo);
  for (int k = 1; k <= n; ++k) {
    const long double w1 = k == n ? nyquist * (1.0L - 1e-15L) : lo * std::pow(1e9L, static_cast<long double>(k) / n);
    const long double g1 = log_gain(w1), i1 = imag(w1);
    if ((g0 > 0.0L) != (g1 > 0.0L)) {
      const long double w = bisect(log_gain, w0, w1);
      long double pm = std::arg(at(w)) * 180.0L / M_PIl + 180.0L;
      if (pm > 180.0L) pm -= 360.0L;
      r.phase.emplace_back(w, pm);
    }
    if ((i0 > 0.0L) != (i1 > 0.0L)) {
      const long double w = bisect(imag, w0, w1);
      if (at(w).real() < 0.0L) r.gain.emplace_back(w, -20.0L * std::log10(std::abs(at(w))));
    }
    w0 = w1;
    g0 = g1;
    i0 = i1;
  }
  const Cld nyq = poly_at(l.num(), -1.0L) / poly_at(l.den(), -1.0L);
  if (nyq.real() < 0.0L) r.gain.emplace_back(nyquist, -20.0L * std::log10(std::abs(nyq)));
  return r;
}

struct FastLoop {
  const char* name;
  TransferFunction l;
};

// Loops sampled 100 to 1000 times faster than their fastest pole, as telemetry samples a slow
// vehicle: the poles of L(z) crowd within 1e-3 of z = 1. Every crossing must be found, with the
// long double reference's frequency and margin.
TEST(Margin, FastSampledLoopsHaveEveryCrossingOfTheReference) {
  const TransferFunction lag3({1.0}, {1.0, 3.0, 3.0, 1.0});
  const std::vector<FastLoop> loops{
      {"PI and a third-order lag", series(pid(1.2, 0.3), lag3)},
      {"PI and a third-order lag, unstable (negative margins)", series(pid(6.0, 3.0), lag3)},
      {"paper heave eq 30 with its MPA PI", series(pid(vehicle::paper_heave_mpa.kp, vehicle::paper_heave_mpa.ki), vehicle::paper_heave())},
      {"paper yaw eq 29 with its MPRL PI", series(pid(vehicle::paper_yaw_mprl.kp, vehicle::paper_yaw_mprl.ki), vehicle::paper_yaw())},
      {"lightly damped with an integrator", TransferFunction({2.0, 1.0}, {1.0, 0.3, 4.0, 0.0})},
  };
  bool negative_pm = false;
  for (const FastLoop& f : loops) {
    double fastest = 0.0;
    for (const Complex& p : poles(f.l)) fastest = std::max(fastest, std::abs(p));
    for (double ratio : {100.0, 300.0, 1000.0}) {
      const double ts = 1.0 / (ratio * fastest);
      const TransferFunction ld = c2d(f.l, ts);
      SCOPED_TRACE(std::string(f.name) + ", Ts = " + std::to_string(ts));
      const Margins m = margin(ld);
      const ReferenceCrossings ref = reference_crossings(ld);
      ASSERT_EQ(m.gain_margins.size(), ref.gain.size());
      ASSERT_EQ(m.phase_margins.size(), ref.phase.size());
      for (std::size_t k = 0; k < ref.gain.size(); ++k) {
        EXPECT_NEAR(m.gain_margins[k].w, static_cast<double>(ref.gain[k].first), 1e-6 * static_cast<double>(ref.gain[k].first));
        EXPECT_NEAR(m.gain_margins[k].gain_db, static_cast<double>(ref.gain[k].second), 1e-5);
      }
      for (std::size_t k = 0; k < ref.phase.size(); ++k) {
        EXPECT_NEAR(m.phase_margins[k].w, static_cast<double>(ref.phase[k].first), 1e-6 * static_cast<double>(ref.phase[k].first));
        EXPECT_NEAR(m.phase_margins[k].phase_deg, static_cast<double>(ref.phase[k].second), 1e-5);
        negative_pm = negative_pm || ref.phase[k].second < 0.0L;
      }
      // The continuous loop's phase margin, less the hold's half-sample delay, as Ts -> 0 (its gain
      // margin moves at first order in Ts, with the phase crossover; a PI loop with a second-order
      // plant has none, the sampled one has one near Nyquist).
      const Margins mc = margin(f.l);
      ASSERT_EQ(m.phase_margins.size(), mc.phase_margins.size());
      EXPECT_NEAR(m.phase_margin_deg, mc.phase_margin_deg - *mc.wcp * ts / 2.0 * deg, 0.05);
      EXPECT_EQ(m.closed_loop_stable, mc.closed_loop_stable);
      if (mc.wcg) {
        EXPECT_TRUE(m.wcg.has_value());
      }
    }
  }
  EXPECT_TRUE(negative_pm);
}

}  // namespace
}  // namespace microrov::lti
