// Heading integration and the gyro bias learnt while disarmed and still.
#include "logic/heading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace fw = microrov::fw;

namespace {
constexpr float dt = 0.02f;
int16_t counts(float rad_s) { return static_cast<int16_t>(std::lround(rad_s / fw::mpu6050::rad_s_per_lsb)); }
}  // namespace

TEST(Heading, ScaleIs131LsbPerDegreePerSecond) {
  EXPECT_NEAR(131.0f * fw::mpu6050::rad_s_per_lsb, 3.14159265f / 180.0f, 1e-9f);
}

TEST(Heading, IntegratesAndWraps) {
  fw::HeadingEstimator h;
  const int16_t r = counts(0.5f);  // 0.5 rad/s for 10 s: 5 rad, wrapped to 5 - 2 pi
  for (int k = 0; k < 500; ++k) h.update(r, dt, false, 0);
  const float expected = static_cast<float>(r) * fw::mpu6050::rad_s_per_lsb * 10.0f - fw::two_pi_f;
  EXPECT_NEAR(h.heading(), expected, 1e-3f);
  EXPECT_GE(h.heading(), -fw::pi_f);
  EXPECT_LT(h.heading(), fw::pi_f);
}

TEST(Heading, BiasIsTheMeanOfTheLastStillWindow) {
  fw::HeadingEstimator h;
  const int16_t still = counts(0.02f);
  for (int k = 0; k < fw::bias_window; ++k) h.update(static_cast<int16_t>(k % 2 == 0 ? 20 : 24), dt, true, still);
  ASSERT_TRUE(h.bias_valid());
  EXPECT_NEAR(h.bias(), 22.0f * fw::mpu6050::rad_s_per_lsb, 1e-6f);
  // With the bias removed, a still vehicle keeps its heading.
  const float psi = h.heading();
  for (int k = 0; k < 1000; ++k) h.update(22, dt, false, still);
  EXPECT_NEAR(h.heading(), psi, 1e-5f);
  EXPECT_NEAR(h.rate(), 0.0f, 1e-7f);
}

TEST(Heading, MovingWindowDoesNotTeachTheBias) {
  fw::HeadingEstimator h;
  const int16_t still = counts(0.02f);
  for (int k = 0; k < fw::bias_window; ++k) h.update(static_cast<int16_t>(k < 25 ? 0 : 300), dt, true, still);
  EXPECT_FALSE(h.bias_valid());
  EXPECT_EQ(h.bias(), 0.0f);
}

TEST(Heading, ArmedHoldsTheLastBias) {
  fw::HeadingEstimator h;
  const int16_t still = counts(0.02f);
  for (int k = 0; k < fw::bias_window; ++k) h.update(10, dt, true, still);
  ASSERT_NEAR(h.bias(), 10.0f * fw::mpu6050::rad_s_per_lsb, 1e-7f);
  for (int k = 0; k < 3 * fw::bias_window; ++k) h.update(15, dt, false, still);  // armed, a slow turn
  EXPECT_NEAR(h.bias(), 10.0f * fw::mpu6050::rad_s_per_lsb, 1e-7f);
  EXPECT_NEAR(h.rate(), 5.0f * fw::mpu6050::rad_s_per_lsb, 1e-7f);
}

TEST(Heading, WrapPi) {
  EXPECT_NEAR(fw::wrap_pi(3.5f), 3.5f - fw::two_pi_f, 1e-6f);
  EXPECT_NEAR(fw::wrap_pi(-3.5f), -3.5f + fw::two_pi_f, 1e-6f);
  EXPECT_EQ(fw::wrap_pi(1.0f), 1.0f);
  uint32_t bits;
  std::memcpy(&bits, &fw::pi_f, sizeof bits);
  EXPECT_EQ(bits, fw::pi_f_bits);
  EXPECT_EQ(fw::wrap_pi(fw::pi_f), fw::pi_f - fw::two_pi_f);  // pi is outside [-pi, pi)
  EXPECT_EQ(fw::wrap_pi(-fw::pi_f), -fw::pi_f);              // -pi is inside
  const float below = std::nextafter(fw::pi_f, 0.0f);
  EXPECT_EQ(fw::wrap_pi(below), below);
  EXPECT_EQ(fw::wrap_pi(-below), -below);
  EXPECT_EQ(fw::wrap_pi(std::nextafter(-fw::pi_f, -4.0f)), std::nextafter(-fw::pi_f, -4.0f) + fw::two_pi_f);
  EXPECT_EQ(fw::wrap_pi(0.0f), 0.0f);
  EXPECT_EQ(fw::wrap_pi(-0.0f), -0.0f);
  for (float a = -9.4f; a < 9.4f; a += 0.01f) {  // the old two-comparison form, everywhere
    float ref = a;
    if (ref >= fw::pi_f) ref -= fw::two_pi_f;
    if (ref < -fw::pi_f) ref += fw::two_pi_f;
    ASSERT_EQ(fw::wrap_pi(a), ref) << a;
  }
}
