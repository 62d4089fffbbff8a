// The vehicle's sensors, each with its own seeded random stream: a pressure depth sensor and a
// z-axis rate gyro whose integral is the heading (the IMU has no magnetometer). A disabled
// sensor is ideal: it returns the truth.
#pragma once

#include <cstdint>
#include <random>

#include "microrov/vehicle/params.hpp"

namespace microrov::vehicle {

class DepthSensor {
 public:
  DepthSensor(const DepthSensorParams& p, std::uint64_t seed);
  // Takes a sample when one is due at time t (its own rate), returns the latest sample.
  double sample(double t, double true_depth_m);

 private:
  DepthSensorParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  double next_t_ = 0.0;
  double value_ = 0.0;
};

class Gyro {
 public:
  Gyro(const GyroParams& p, std::uint64_t seed, double initial_heading_rad);
  // Samples the rate when due and integrates it into the heading.
  void sample(double t, double true_rate_rad_s, double true_heading_rad);
  double rate() const { return rate_; }
  double heading() const { return heading_; }
  double bias() const { return bias_; }

 private:
  GyroParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  double next_t_ = 0.0;
  double last_t_ = 0.0;
  double bias_;
  double rate_ = 0.0;
  double heading_;
  bool first_ = true;
};

}  // namespace microrov::vehicle
