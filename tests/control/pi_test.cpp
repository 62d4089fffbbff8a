#include "microrov/control/pi.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace microrov::control {
namespace {

PiConfig<double> config(double kp, double ki) {
  PiConfig<double> c;
  c.kp = kp;
  c.ki = ki;
  c.ts = 0.1;
  c.out_min = -10.0;
  c.out_max = 10.0;
  return c;
}

TEST(Pi, ProportionalPlusForwardEulerIntegral) {
  Pi<double> pi(config(2.0, 0.5));
  EXPECT_DOUBLE_EQ(pi.update(1.0, 0.0), 2.0);            // kp e, integrator still 0
  EXPECT_DOUBLE_EQ(pi.update(1.0, 0.0), 2.0 + 0.05);     // + ts ki e
  EXPECT_DOUBLE_EQ(pi.integrator(), 0.1);
}

TEST(Pi, ClampingStopsWindUpWhileSaturated) {
  Pi<double> pi(config(1.0, 10.0));
  for (int i = 0; i < 100; ++i) pi.update(50.0, 0.0);  // saturated high the whole time
  EXPECT_TRUE(pi.saturated());
  const double wound = pi.integrator();
  EXPECT_LE(wound, 10.0);  // it stopped as soon as the output reached the limit
  // The error reverses: the output leaves the limit at once instead of unwinding for seconds.
  EXPECT_LT(pi.update(-1.0, 0.0), 10.0);
}

TEST(Pi, BackCalculationBleedsTheIntegrator) {
  PiConfig<double> c = config(1.0, 10.0);
  c.anti_windup = AntiWindup::back_calculation;
  c.tracking_gain = 5.0;
  Pi<double> pi(c);
  for (int i = 0; i < 500; ++i) pi.update(50.0, 0.0);
  // Steady state of I' = ki e + kt (u_sat - u): I = u_sat - kp e + ki e / kt.
  EXPECT_NEAR(pi.integrator(), 10.0 - 50.0 + 10.0 * 50.0 / 5.0, 1e-6);
  PiConfig<double> n = config(1.0, 10.0);
  n.anti_windup = AntiWindup::none;
  Pi<double> free(n);
  for (int i = 0; i < 500; ++i) free.update(50.0, 0.0);
  EXPECT_NEAR(free.integrator(), 500 * 0.1 * 10.0 * 50.0, 1e-6);
}

TEST(Pi, GainChangeIsBumpless) {
  Pi<double> pi(config(2.0, 1.0));
  for (int i = 0; i < 10; ++i) pi.update(1.0, 0.3);
  const double before = pi.output();
  pi.set_gains(5.0, 3.0);
  // Same error, new gains: the output continues from where it was.
  // The step after "before" integrated with the old ki.
  EXPECT_NEAR(pi.update(1.0, 0.3), before + 0.1 * 1.0 * 0.7, 1e-12);
}

TEST(Pi, ManualToAutomaticIsBumplessAndKeepsTheIntegrator) {
  Pi<double> pi(config(2.0, 1.0));
  pi.set_manual(4.0);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(pi.update(1.0, 0.5), 4.0);
  pi.set_automatic();
  EXPECT_NEAR(pi.update(1.0, 0.5), 4.0, 1e-12);  // picks up from the manual output
  EXPECT_NEAR(pi.integrator(), 4.0 - 2.0 * 0.5 + 0.1 * 0.5, 1e-12);
}

TEST(Pi, DerivativeActsOnTheMeasurementOnly) {
  PiConfig<double> c = config(0.0, 0.0);
  c.kd = 1.0;
  Pi<double> pi(c);
  pi.update(0.0, 0.0);
  EXPECT_DOUBLE_EQ(pi.update(5.0, 0.0), 0.0);    // a setpoint step gives no kick
  EXPECT_DOUBLE_EQ(pi.update(5.0, 0.1), -1.0);   // -kd dy/dt = -0.1/0.1
}

TEST(Pi, FloatInstantiation) {
  PiConfig<float> c;
  c.kp = 1.0f;
  c.ki = 1.0f;
  c.ts = 0.02f;
  Pi<float> pi(c);
  EXPECT_FLOAT_EQ(pi.update(1.0f, 0.0f), 1.0f);
}

// The firmware's lean build is the same PI, sample for sample, through saturation, a gain
// change and a manual spell; it takes kd as 0 and back-calculation as clamping.
TEST(Pi, LeanBuildEqualsTheFullOneForAClampedPi) {
  PiConfig<float> c;
  c.kp = 400.0f;
  c.ki = 104.0f;
  c.ts = 0.02f;
  c.out_min = -500.0f;
  c.out_max = 500.0f;
  Pi<float> full(c);
  Pi<float, PiLean> lean(c);
  for (int k = 0; k < 600; ++k) {
    const float sp = k < 200 ? 2.0f : (k < 400 ? -0.5f : 0.3f);  // saturates, then not
    const float y = 0.001f * static_cast<float>(k % 37);
    if (k == 250) {
      full.set_gains(300.0f, 80.0f);
      lean.set_gains(300.0f, 80.0f);
    }
    if (k == 300) {
      full.set_manual(-120.0f);
      lean.set_manual(-120.0f);
    }
    if (k == 350) {
      full.set_automatic();
      lean.set_automatic();
    }
    ASSERT_EQ(lean.update(sp, y), full.update(sp, y)) << k;
    ASSERT_EQ(lean.integrator(), full.integrator()) << k;
    ASSERT_EQ(lean.saturated(), full.saturated()) << k;
  }
  PiConfig<float> d = c;
  d.kd = 5.0f;
  d.anti_windup = AntiWindup::back_calculation;
  const Pi<float, PiLean> trimmed(d);
  EXPECT_EQ(trimmed.config().kd, 0.0f);
  EXPECT_EQ(trimmed.config().anti_windup, AntiWindup::clamping);
  EXPECT_EQ(Pi<float>(d).config().kd, 5.0f);
}

}  // namespace
}  // namespace microrov::control

namespace microrov::control {
namespace {

// Symmetric limits take the one-comparison path: the same outputs, saturation and anti-windup as
// the general path, for both signs and at the limits themselves.
TEST(Pi, SymmetricLimitsGiveTheSameLoopAsTheGeneralPath) {
  PiConfig<double> sym;
  sym.kp = 50.0;
  sym.ki = 20.0;
  sym.ts = 0.02;
  sym.out_min = -10.0;
  sym.out_max = 10.0;
  PiConfig<double> asym = sym;
  asym.out_min = -10.0 - 1e-12;  // not symmetric: the general path
  Pi<double> a(sym), b(asym);
  for (int k = 0; k < 400; ++k) {
    const double sp = (k / 50) % 2 == 0 ? 0.5 : -0.5;  // saturates both ways
    const double y = 0.002 * (k % 40);
    const double ua = a.update(sp, y), ub = b.update(sp, y);
    ASSERT_NEAR(ua, ub, 1e-9) << k;
    ASSERT_EQ(a.saturated(), b.saturated()) << k;
    ASSERT_NEAR(a.integrator(), b.integrator(), 1e-9) << k;
  }
  Pi<double> edge(sym);
  EXPECT_EQ(edge.update(0.2, 0.0), 10.0);  // exactly at the limit: not saturated
  EXPECT_FALSE(edge.saturated());
  EXPECT_EQ(edge.update(-1.0, 0.0), -10.0);
  EXPECT_TRUE(edge.saturated());
}

TEST(FloatOps, GreaterThanANonNegativeFloatByItsBits) {
  for (float b : {0.0f, 0.2f, 5.0f, 30.0f})
    for (float a : {-100.0f, -1.0f, -0.0f, 0.0f, 0.1999f, 0.2f, 0.2001f, 4.9f, 5.0f, 5.1f, 1e6f, HUGE_VALF, -HUGE_VALF,
                    std::nanf(""), -std::nanf("")})
      EXPECT_EQ(greater_than_nonnegative(a, b), a > b) << a << " > " << b;
  EXPECT_TRUE(is_zero(-0.0f));
  EXPECT_FALSE(is_zero(1e-30f));
}

TEST(FloatOps, SignTestsByBitsAgreeWithComparisons) {
  for (float v : {-1e30f, -3.0f, -1e-40f, -0.0f, 0.0f, 1e-40f, 2.5f, 1e30f}) {
    EXPECT_EQ(is_positive(v), v > 0.0f) << v;
    EXPECT_EQ(is_negative(v), v < 0.0f) << v;
    EXPECT_EQ(is_positive(static_cast<double>(v)), v > 0.0f) << v;
    EXPECT_EQ(is_negative(static_cast<double>(v)), v < 0.0f) << v;
  }
}

}  // namespace
}  // namespace microrov::control
