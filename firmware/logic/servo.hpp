// Servo-pulse thruster outputs for the ESCs of common ROV thrusters: a command maps to a pulse
// width about 1500 us (neutral), full forward at SRV_MAX_US, full reverse at SRV_MIN_US, at
// SRV_RATE_HZ pulses a second. A nonzero command starts past the ESC's dead band (SRV_DB_US
// either side of 1500 us), so that the smallest command the loops ask for still turns the
// propeller; SRV_REV_* reverse a thruster wired or mounted the other way. Widths are in
// Timer1 counts of 0.5 us (F_CPU / 8).
#ifndef MICROROV_FW_SERVO_HPP
#define MICROROV_FW_SERVO_HPP

#include <stdint.h>

#include "params.hpp"

namespace microrov {
namespace fw {

constexpr uint8_t servo_counts_per_us = 2;
constexpr uint16_t servo_neutral_us = 1500;

struct ServoConfig {
  bool enabled = false;       // THR_MODE 1; false: the H-bridges' PWM + direction
  uint16_t period = 40000;    // counts per pulse period
  uint16_t min_us = 1100, max_us = 1900, deadband_us = 0;
  uint8_t reverse = 0;        // bit 0 vertical, 1 left, 2 right
};

inline ServoConfig servo_config(const ParamStore& p) {
  ServoConfig c;
  c.enabled = p[p_thr_mode] != 0.0f;
  c.period = static_cast<uint16_t>(1000000u * servo_counts_per_us / static_cast<uint16_t>(p[p_srv_rate_hz]));
  c.min_us = static_cast<uint16_t>(p[p_srv_min_us]);
  c.max_us = static_cast<uint16_t>(p[p_srv_max_us]);
  c.deadband_us = static_cast<uint16_t>(p[p_srv_db_us]);
  c.reverse = static_cast<uint8_t>((p[p_srv_rev_v] != 0.0f ? 1u : 0u) | (p[p_srv_rev_l] != 0.0f ? 2u : 0u) |
                                   (p[p_srv_rev_r] != 0.0f ? 4u : 0u));
  return c;
}

// The pulse width in counts for command u of a thruster whose full command is full_u. Zero
// (and NaN) is exactly neutral; the dead band is clipped to the span it sits in.
inline uint16_t servo_counts(float u, float full_u, bool reverse, const ServoConfig& c) {
  if (reverse) u = -u;
  const uint16_t neutral = servo_neutral_us * servo_counts_per_us;
  if (!(u > 0.0f || u < 0.0f)) return neutral;
  float f = __builtin_fabsf(u) / full_u;
  if (f > 1.0f) f = 1.0f;
  const uint16_t span_us = u > 0.0f ? c.max_us - servo_neutral_us : servo_neutral_us - c.min_us;
  const uint16_t db_us = c.deadband_us < span_us ? c.deadband_us : span_us;
  const uint16_t off = static_cast<uint16_t>((db_us + f * (span_us - db_us)) * servo_counts_per_us + 0.5f);
  return u > 0.0f ? static_cast<uint16_t>(neutral + off) : static_cast<uint16_t>(neutral - off);
}

}  // namespace fw
}  // namespace microrov

#endif
