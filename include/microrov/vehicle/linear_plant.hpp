// A Plant made of transfer functions (by default the paper's eqs 30, 29 and 17): depth from
// u_heave, yaw from u_yaw plus the coupling from u_heave. Each is simulated by its exact
// zero-order-hold discretisation at the internal step, with the same sensors as the Simulator.
#pragma once

#include <cstdint>

#include "microrov/lti/state_space.hpp"
#include "microrov/vehicle/params.hpp"
#include "microrov/vehicle/plant.hpp"
#include "microrov/vehicle/sensors.hpp"

namespace microrov::vehicle {

class LinearPlant : public Plant {
 public:
  // heave: z / u_heave, yaw: psi / u_yaw, coupled: psi / u_heave (continuous, proper).
  // Inputs are the commands' deviations from zero; sensors, step and rate come from p.
  LinearPlant(const lti::TransferFunction& heave, const lti::TransferFunction& yaw, const lti::TransferFunction& coupled,
              const VehicleParams& p, std::uint64_t seed);
  // The paper's models with the default vehicle's sensors.
  static LinearPlant paper(std::uint64_t seed, const VehicleParams& p);

  Commands settle(double depth_m, std::optional<double> yaw_rad) override;
  void set_commands(const Commands& u) override { u_ = u; }
  void advance(double duration_s) override;
  Measurement measure() override;
  Truth truth() const override;
  double time() const override { return static_cast<double>(steps_) * dt_; }

 private:
  struct Channel {
    Eigen::MatrixXd a, b, c;
    double d = 0.0;
    Eigen::VectorXd x;
    double output(double u) const { return (c * x)(0, 0) + d * u; }
    void step(double u);
    void settle(double u);  // the steady state for a constant input
    double dcgain() const;
  };
  static Channel make_channel(const lti::TransferFunction& g, double dt);

  Channel heave_, yaw_, coupled_;
  double dt_;
  Commands u_;
  long long steps_ = 0;
  VehicleParams p_;
  std::uint64_t seed_;
  DepthSensor depth_;
  Gyro gyro_;
  double last_yaw_ = 0.0, yaw_rate_ = 0.0;
};

}  // namespace microrov::vehicle
