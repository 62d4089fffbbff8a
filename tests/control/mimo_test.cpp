#include "microrov/control/mimo_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "microrov/control/specs.hpp"

namespace microrov::control {
namespace {

MimoConfig<double> config() {
  MimoConfig<double> c;
  c.heave.kp = 400;
  c.heave.ki = 0;
  c.heave.out_min = -500;
  c.heave.out_max = 500;
  c.yaw.kp = 100;
  c.yaw.ki = 0;
  c.yaw.out_min = -300;
  c.yaw.out_max = 300;
  return c;
}

TEST(MimoController, MixesHeaveAndYawOntoTheThrusters) {
  MimoController<double> m(config());
  const ThrusterCommands<double> u = m.update(1.5, 1.0, 0.2, 0.0, 50.0);
  EXPECT_DOUBLE_EQ(u.vertical, 200.0);       // 400 * 0.5 m
  EXPECT_DOUBLE_EQ(u.left, 50.0 + 20.0);     // surge + u_yaw
  EXPECT_DOUBLE_EQ(u.right, 50.0 - 20.0);    // surge - u_yaw
}

TEST(MimoController, YawKeepsPriorityOverSurgeAtTheLimit) {
  MimoController<double> m(config());
  const ThrusterCommands<double> u = m.update(1.0, 1.0, 2.5, 0.0, 200.0);  // u_yaw = 250
  EXPECT_DOUBLE_EQ(u.left, 300.0);   // surge cut to 50 so that the differential stays 250
  EXPECT_DOUBLE_EQ(u.right, -200.0);
  EXPECT_DOUBLE_EQ(u.left - u.right, 500.0);
}

TEST(MimoController, FeedForwardCancelsTheKnownCoupling) {
  MimoConfig<double> c = config();
  c.heave_to_yaw_ff = -0.1;
  MimoController<double> m(c);
  const ThrusterCommands<double> u = m.update(2.0, 1.0, 0.0, 0.0);  // u_heave = 400
  EXPECT_DOUBLE_EQ(m.u_yaw(), -40.0);
  EXPECT_DOUBLE_EQ(u.left, -40.0);
  EXPECT_DOUBLE_EQ(u.right, 40.0);
  EXPECT_DOUBLE_EQ(m.update(10.0, 0.0, 0.0, 0.0).vertical, 500.0);  // clipped to the thruster
}

// The firmware forms the wrapped heading error itself: the same commands as setpoint and
// measurement would give, sample for sample, saturation, feed-forward and surge included.
TEST(MimoController, UpdateWithTheYawErrorMatchesSetpointAndMeasurement) {
  MimoConfig<float> c;
  c.heave.kp = 750.85f;
  c.heave.ki = 188.51f;
  c.heave.ts = 0.02f;
  c.heave.out_min = -500.0f;
  c.heave.out_max = 500.0f;
  c.yaw.kp = 147.8f;
  c.yaw.ki = 46.61f;
  c.yaw.ts = 0.02f;
  c.yaw.out_min = -300.0f;
  c.yaw.out_max = 300.0f;
  c.heave.anti_windup = c.yaw.anti_windup = AntiWindup::clamping;
  c.heave_to_yaw_ff = -0.1016f;
  MimoController<float, PiLean> a(c), b(c);
  bool pi_saturated = false, rear_saturated = false;  // the sequence reaches both limits
  for (int k = 0; k < 500; ++k) {
    const float depth = 1.0f + 0.5f * std::sin(0.05f * static_cast<float>(k));
    const float yaw = 0.8f * std::cos(0.03f * static_cast<float>(k)), yaw_sp = k < 250 ? 0.5f : -1.5f;
    const float surge = k % 100 < 50 ? 0.0f : 250.0f;
    const ThrusterCommands<float> ua = a.update(1.2f, depth, yaw_sp, yaw, surge);
    const ThrusterCommands<float> ub = b.update_with_yaw_error(1.2f, depth, yaw_sp - yaw, surge);
    ASSERT_EQ(ua.vertical, ub.vertical) << k;
    ASSERT_EQ(ua.left, ub.left) << k;
    ASSERT_EQ(ua.right, ub.right) << k;
    pi_saturated = pi_saturated || a.yaw().saturated() || a.heave().saturated();
    rear_saturated = rear_saturated || std::max(std::abs(ua.left), std::abs(ua.right)) == 300.0f;
  }
  EXPECT_TRUE(pi_saturated);
  EXPECT_TRUE(rear_saturated);
}

TEST(MimoController, ThrusterLimitsClipBothSignsAndPassNaNOn) {
  MimoConfig<float> c;
  c.heave.kp = 1000.0f;
  c.yaw.kp = 1000.0f;  // the PI limits stay wide: only the thruster limits act
  c.vertical_limit = 500.0f;
  c.rear_limit = 300.0f;
  MimoController<float> m(c);
  ThrusterCommands<float> u = m.update(-1.0f, 0.0f, 0.7f, 0.0f);
  EXPECT_EQ(u.vertical, -500.0f);
  EXPECT_EQ(u.left, 300.0f);
  EXPECT_EQ(u.right, -300.0f);
  u = m.update(0.2f, 0.0f, -0.1f, 0.0f);  // inside the limits: untouched
  EXPECT_FLOAT_EQ(u.vertical, 200.0f);
  EXPECT_FLOAT_EQ(u.left, -100.0f);
  u = m.update(0.5f, 0.0f, 0.0f, 0.0f);  // exactly at the limit
  EXPECT_EQ(u.vertical, 500.0f);
  u = m.update(std::nanf(""), 0.0f, 0.0f, 0.0f);  // no silent number from a NaN
  EXPECT_TRUE(std::isnan(u.vertical));
}

TEST(Specs, SectionFiveCriteria) {
  const AxisVerdict ok = check({true, 4.4, 14.8, 9.0, INFINITY, 71.4}, heave_specs);
  EXPECT_TRUE(ok.all());
  EXPECT_TRUE(ok.phase_margin);
  const AxisVerdict yaw = check({true, 3.0, 22.0, 4.3, INFINITY, 39.5}, yaw_specs);  // the paper's root-locus yaw
  EXPECT_TRUE(yaw.peak_time);
  EXPECT_FALSE(yaw.overshoot);
  EXPECT_TRUE(yaw.settling_time);
  EXPECT_FALSE(yaw.phase_margin);
  EXPECT_TRUE(phase_margin_rule(ok, yaw));  // 60 deg in at least one DoF
  EXPECT_FALSE(check({true, 1, 1, 1, 12.0, 80}, yaw_specs).gain_margin);
  EXPECT_FALSE(check({false, 1, 1, 1, INFINITY, 80}, yaw_specs).all());
}

}  // namespace
}  // namespace microrov::control
