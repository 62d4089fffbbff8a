// The station's planar position estimate. The vehicle has no position sensor (no DVL, no USBL),
// so the track is dead reckoning: the rear thrusters' commands as the vehicle reports them
// (SERVO_OUTPUT_RAW) give the surge thrust through the thruster model, the surge model of the
// vehicle's parameters gives the speed, and the measured heading turns it into North and East
// from the point where the estimate started. The tether's surge drag uses the tether paid out
// as estimated (depth plus the estimated range). Currents, a wrong drag model and the gyro's
// heading drift all make the error grow with the distance run.
#pragma once

#include "microrov/vehicle/params.hpp"

namespace microrov::station {

class DeadReckoning {
 public:
  explicit DeadReckoning(const vehicle::VehicleParams& p) : p_(p) {}

  // Advances to time t_s (the vehicle's clock) with the rear commands (command units) and the
  // heading (rad, from North) and depth (m) measured then. The first call only sets the clock;
  // a clock that goes back (a reboot) restarts at the origin. Inputs that are not finite are
  // ignored, and a gap longer than max_gap_s (the link was down, or a corrupted clock) is not
  // integrated: the estimate holds across it instead of spinning through hours of sub-steps;
  // nor is a step that would leave the estimate non-finite (values far outside the model).
  static constexpr double max_gap_s = 5.0;
  void update(double t_s, double left_units, double right_units, double heading_rad, double depth_m);
  void reset();

  double north_m() const { return north_; }
  double east_m() const { return east_; }
  double speed_m_s() const { return u_; }
  bool started() const { return t_ >= 0.0; }

 private:
  vehicle::VehicleParams p_;
  double t_ = -1.0;
  double u_ = 0.0, north_ = 0.0, east_ = 0.0;
  double thrust_ = 0.0;  // the pair's lagged common-mode thrust, N
};

}  // namespace microrov::station
