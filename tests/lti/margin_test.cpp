#include "microrov/lti/margin.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "microrov/lti/discretize.hpp"
#include "microrov/lti/frequency_response.hpp"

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

}  // namespace
}  // namespace microrov::lti
