#include "microrov/vehicle/sensors.hpp"

#include <cmath>

namespace microrov::vehicle {

namespace {
// Distinct, reproducible streams per sensor from one user seed.
std::mt19937_64 stream(std::uint64_t seed, std::uint64_t id) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(id)};
  return std::mt19937_64(seq);
}
constexpr double eps_t = 1e-9;  // sample instants are compared with a tolerance of a nanosecond
}  // namespace

// An ideal (disabled) sensor draws nothing, so it skips deriving its stream: a seed sequence over
// the generator's 312 words, microseconds that a closed-loop evaluation pays four times.
DepthSensor::DepthSensor(const DepthSensorParams& p, std::uint64_t seed)
    : p_(p), rng_(p.enabled ? stream(seed, 1) : std::mt19937_64()) {}

double DepthSensor::sample(double t, double true_depth_m) {
  if (!p_.enabled) return value_ = true_depth_m;
  if (t + eps_t >= next_t_) {
    double v = true_depth_m + p_.noise_std_m * noise_(rng_);
    if (p_.quantization_m > 0.0) v = std::round(v / p_.quantization_m) * p_.quantization_m;
    value_ = v;
    next_t_ += 1.0 / p_.rate_hz;
    if (next_t_ < t) next_t_ = t + 1.0 / p_.rate_hz;  // a long gap: resynchronise
  }
  return value_;
}

Gyro::Gyro(const GyroParams& p, std::uint64_t seed, double initial_heading_rad)
    : p_(p), rng_(p.enabled ? stream(seed, 2) : std::mt19937_64()), bias_(p.bias_initial_rad_s), heading_(initial_heading_rad) {}

void Gyro::sample(double t, double true_rate_rad_s, double true_heading_rad) {
  if (!p_.enabled) {
    rate_ = true_rate_rad_s;
    heading_ = true_heading_rad;
    return;
  }
  if (t + eps_t < next_t_) return;
  const double dt = first_ ? 0.0 : t - last_t_;
  if (!first_) {
    // The heading integrates the rate measured over the last interval (trapezoid would need the
    // next sample; the firmware does the same rectangle rule).
    heading_ += rate_ * dt;
    bias_ += p_.bias_walk_rad_s_per_sqrt_s * std::sqrt(dt) * noise_(rng_);
  }
  rate_ = true_rate_rad_s + bias_ + p_.noise_std_rad_s * noise_(rng_);
  first_ = false;
  last_t_ = t;
  next_t_ += 1.0 / p_.rate_hz;
  if (next_t_ < t) next_t_ = t + 1.0 / p_.rate_hz;
}

}  // namespace microrov::vehicle
