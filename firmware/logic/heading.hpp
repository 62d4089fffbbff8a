// Heading from the z-gyro: integrate the bias-corrected yaw rate, wrapped to [-pi, pi).
// The bias is learnt only while disarmed and still: the rate is averaged over a window of
// bias_window samples, and the average replaces the bias when the window's spread (max - min)
// stayed within the stillness threshold. Armed, the last estimate is held: a turning vehicle
// would teach the integrator its own yaw rate.
#ifndef MICROROV_FW_HEADING_HPP
#define MICROROV_FW_HEADING_HPP

#include <stdint.h>

namespace microrov {
namespace fw {

constexpr float pi_f = 3.14159265f;
constexpr float two_pi_f = 6.28318531f;

// Wraps an angle difference to [-pi, pi); one correction suffices for |a| < 3 pi. |a| is
// compared with pi on the bit patterns (non-negative floats order as their bits do): one integer
// comparison in the control step instead of two float library calls on the AVR.
constexpr uint32_t pi_f_bits = 0x40490FDBu;  // the bits of pi_f (tests/firmware check it)
inline float wrap_pi(float a) {
  uint32_t b;
  __builtin_memcpy(&b, &a, sizeof b);
  const uint32_t mag = b & 0x7FFFFFFFu;
  if (mag < pi_f_bits || (mag == pi_f_bits && (b >> 31) != 0)) return a;  // in [-pi, pi) already
  return a - __builtin_copysignf(two_pi_f, a);
}

namespace mpu6050 {
constexpr uint8_t i2c_address = 0x68;
constexpr uint8_t reg_config = 0x1A;        // DLPF_CFG
constexpr uint8_t reg_gyro_config = 0x1B;   // FS_SEL
constexpr uint8_t reg_gyro_zout_h = 0x47;
constexpr uint8_t reg_pwr_mgmt_1 = 0x6B;
constexpr uint8_t reg_who_am_i = 0x75;
constexpr uint8_t who_am_i = 0x68;
constexpr uint8_t dlpf_44hz = 3;            // below the 25 Hz Nyquist of a 50 Hz loop
constexpr uint8_t fs_250dps = 0;            // 131 LSB per deg/s
constexpr uint8_t clock_pll_x = 1;          // wake up, PLL on the x gyro
constexpr float rad_s_per_lsb = 3.14159265f / (180.0f * 131.0f);
}  // namespace mpu6050

constexpr uint8_t bias_window = 50;  // samples: 1 s at 50 Hz

// Works on the gyro's raw counts: the bias window's sum, minimum and maximum are integer
// operations (the AVR has no floating-point hardware), and the counts convert once per sample.
class HeadingEstimator {
 public:
  // One sample (raw counts) over dt (s). learn: disarmed, so the bias may be estimated when the
  // window's spread stays within still_counts.
  void update(int16_t raw, float dt, bool learn, int16_t still_counts) {
    if (learn) {
      if (n_ == 0 || raw < lo_) lo_ = raw;
      if (n_ == 0 || raw > hi_) hi_ = raw;
      sum_ += raw;
      if (++n_ == bias_window) {
        if (hi_ - lo_ <= still_counts) {
          bias_ = static_cast<float>(sum_) * (1.0f / bias_window);
          bias_valid_ = true;
        }
        n_ = 0;
        sum_ = 0;
      }
    } else {
      n_ = 0;
      sum_ = 0;
    }
    rate_ = (static_cast<float>(raw) - bias_) * mpu6050::rad_s_per_lsb;
    heading_ = wrap_pi(heading_ + rate_ * dt);
  }

  void set_heading(float h) { heading_ = wrap_pi(h); }
  float heading() const { return heading_; }  // rad, [-pi, pi)
  float rate() const { return rate_; }        // rad/s, bias removed
  float bias() const { return bias_ * mpu6050::rad_s_per_lsb; }  // rad/s
  bool bias_valid() const { return bias_valid_; }

 private:
  float heading_ = 0.0f;
  float rate_ = 0.0f;
  float bias_ = 0.0f;  // counts
  int32_t sum_ = 0;
  int16_t lo_ = 0;
  int16_t hi_ = 0;
  uint8_t n_ = 0;
  bool bias_valid_ = false;
};

}  // namespace fw
}  // namespace microrov

#endif
