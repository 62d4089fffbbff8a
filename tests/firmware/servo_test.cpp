// The servo-pulse mapping (logic/servo.hpp): command -> width, from the parameters.
#include "logic/servo.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fw = microrov::fw;

namespace {
fw::ServoConfig defaults() {
  fw::ParamStore p;
  p.set_defaults();
  return fw::servo_config(p);
}
double us(float u, float full, bool reverse, const fw::ServoConfig& c) {
  return fw::servo_counts(u, full, reverse, c) / static_cast<double>(fw::servo_counts_per_us);
}
}  // namespace

TEST(Servo, DefaultsAreTheHBridgesAnd50HzWhenSwitchedOn) {
  const fw::ServoConfig c = defaults();
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.period, 40000u);  // 20 ms in 0.5 us counts
  EXPECT_EQ(c.min_us, 1100u);
  EXPECT_EQ(c.max_us, 1900u);
  EXPECT_EQ(c.deadband_us, 0u);
  EXPECT_EQ(c.reverse, 0u);
}

TEST(Servo, ParametersSetModeRateAndReversal) {
  fw::ParamStore p;
  p.set_defaults();
  ASSERT_EQ(p.set(fw::p_thr_mode, 1.0f), fw::SetResult::accepted);
  ASSERT_EQ(p.set(fw::p_srv_rate_hz, 400.0f), fw::SetResult::accepted);
  ASSERT_EQ(p.set(fw::p_srv_rev_l, 1.0f), fw::SetResult::accepted);
  const fw::ServoConfig c = fw::servo_config(p);
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.period, 5000u);  // 2.5 ms
  EXPECT_EQ(c.reverse, 2u);
  EXPECT_EQ(p.set(fw::p_srv_rate_hz, 401.0f), fw::SetResult::rejected);
  EXPECT_EQ(p.set(fw::p_srv_rate_hz, 49.0f), fw::SetResult::rejected);
  EXPECT_EQ(p.set(fw::p_srv_rev_v, 0.5f), fw::SetResult::rejected);
  EXPECT_EQ(p.set(fw::p_srv_min_us, 1600.0f), fw::SetResult::rejected);
}

TEST(Servo, WidthsSpanMinToMaxAboutNeutral) {
  const fw::ServoConfig c = defaults();
  EXPECT_EQ(us(0.0f, 500.0f, false, c), 1500.0);
  EXPECT_EQ(us(-0.0f, 500.0f, false, c), 1500.0);
  EXPECT_EQ(us(std::nanf(""), 500.0f, false, c), 1500.0) << "NaN is neutral";
  EXPECT_EQ(us(500.0f, 500.0f, false, c), 1900.0);
  EXPECT_EQ(us(-500.0f, 500.0f, false, c), 1100.0);
  EXPECT_EQ(us(900.0f, 500.0f, false, c), 1900.0) << "beyond full: clipped";
  EXPECT_EQ(us(150.0f, 300.0f, false, c), 1700.0);
  EXPECT_EQ(us(-75.0f, 300.0f, false, c), 1400.0);
  EXPECT_EQ(us(150.0f, 300.0f, true, c), 1300.0) << "reversed";
  EXPECT_EQ(us(1.0f, 300.0f, false, c), 1501.5) << "0.5 us counts";
}

TEST(Servo, ANonzeroCommandStartsPastTheDeadBand) {
  fw::ServoConfig c = defaults();
  c.deadband_us = 30;
  EXPECT_EQ(us(0.0f, 500.0f, false, c), 1500.0);
  EXPECT_NEAR(us(0.01f, 500.0f, false, c), 1530.0, 0.5);
  EXPECT_NEAR(us(-0.01f, 500.0f, false, c), 1470.0, 0.5);
  EXPECT_EQ(us(250.0f, 500.0f, false, c), 1530.0 + 185.0);
  EXPECT_EQ(us(500.0f, 500.0f, false, c), 1900.0) << "full stays full";
  EXPECT_EQ(us(-500.0f, 500.0f, false, c), 1100.0);
  c.min_us = 1480;  // a dead band wider than the span: the span's edge
  EXPECT_EQ(us(-1.0f, 500.0f, false, c), 1480.0);
}
