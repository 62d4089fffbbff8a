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

// The fastest first-order time constant of the model at rest: the thruster lags, the hanging
// tether's depth lag and inertia over linear drag in heave, yaw and surge. On the built-in
// vehicle it is the thruster lag, 0.05 s.
double fastest_time_constant(const VehicleParams& p);

// The coarsest RK4 step that resolves it: half of it. On a lag RK4's one-step error is then
// below (h/tau)^5 / 120 = 2.6e-4 of the step's change; validate() refuses coarser steps.
double max_internal_step(const VehicleParams& p);

// The step of the fast paths (tune::NonlinearEvaluator, ensembles of Scenario runs): the largest
// that divides the control period into whole steps, commands changing only on step boundaries,
// and is at most max_internal_step and the sensor periods. 20 ms for the built-in vehicle at
// 50 Hz (docs/vehicle-model.md). Set it in the parameters, p.internal_step_s = fast_step(p), so
// that the run replays from its configuration through the same Simulator.
double fast_step(const VehicleParams& p);

}  // namespace microrov::vehicle
