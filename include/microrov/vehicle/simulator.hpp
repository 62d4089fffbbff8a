// The nonlinear vehicle integrated with fixed-step RK4, with its sensors.
#pragma once

#include <cstdint>

#include "microrov/vehicle/plant.hpp"
#include "microrov/vehicle/sensors.hpp"

namespace microrov::vehicle {

class Simulator : public Plant {
 public:
  Simulator(const VehicleParams& p, std::uint64_t seed, const State& initial = {});

  Commands settle(double depth_m, std::optional<double> yaw_rad) override;
  void set_commands(const Commands& u) override { u_ = u; }
  void advance(double duration_s) override;
  Measurement measure() override;
  Truth truth() const override;
  double time() const override { return static_cast<double>(steps_) * p_.internal_step_s; }

  // One RK4 step of length h with commands held.
  void step(double h);
  const State& state() const { return x_; }
  const VehicleParams& params() const { return p_; }

 private:
  VehicleParams p_;
  State x_;
  Commands u_;
  long long steps_ = 0;
  std::uint64_t seed_;
  DepthSensor depth_;
  Gyro gyro_;
};

}  // namespace microrov::vehicle
