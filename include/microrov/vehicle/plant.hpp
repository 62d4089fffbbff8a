// What a scenario, a controller or the emulated firmware talks to: the nonlinear Simulator and the
// LinearPlant (the paper's transfer functions) behind one interface.
#pragma once

#include <optional>

#include "microrov/vehicle/dynamics.hpp"

namespace microrov::vehicle {

struct Measurement {
  double depth_m = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_rad_s = 0.0;
};

struct Truth {
  double depth_m = 0.0;
  double heave_velocity_m_s = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_rad_s = 0.0;
  double thrust_vertical_n = 0.0;
  double thrust_left_n = 0.0;
  double thrust_right_n = 0.0;
  double surge_m_s = 0.0;  // the planar track (the nonlinear simulator; 0 for the linear plant)
  double north_m = 0.0;
  double east_m = 0.0;
};

class Plant {
 public:
  virtual ~Plant() = default;
  // Puts the plant at rest at this depth and, if given, this yaw (otherwise the rear thrusters
  // idle and the yaw rests where it balances), restarts time and sensors at 0, and returns the
  // commands that hold it there. Experiments start from here.
  virtual Commands settle(double depth_m, std::optional<double> yaw_rad) = 0;
  virtual void set_commands(const Commands& u) = 0;  // held until changed
  virtual void advance(double duration_s) = 0;       // a whole number of internal steps
  virtual Measurement measure() = 0;                 // latest sensor samples
  virtual Truth truth() const = 0;
  virtual double time() const = 0;
};

}  // namespace microrov::vehicle
