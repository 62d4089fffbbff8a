// What Scenarios I and II are judged by (Figs 20-21): how well the stepped axis tracks, how far
// the held axis is pushed off by the coupling, and the control effort and time spent at the
// thruster limits. Errors use the simulator's true state, not the noisy measurement.
#pragma once

#include <vector>

#include "microrov/vehicle/params.hpp"
#include "microrov/vehicle/record.hpp"

namespace microrov::vehicle {

struct Tracking {
  double rms = 0.0;   // of true - setpoint over the whole record
  double peak = 0.0;  // max |true - setpoint|
};

struct Effort {
  double rms = 0.0;   // of the command's deviation from its first (trim) value
  double peak = 0.0;  // max |command|
};

struct ScenarioMetrics {
  double duration_s = 0.0;
  Tracking depth_m, yaw_rad;
  Effort u_heave, u_yaw;
  double saturated_s = 0.0;           // time with any thruster command at its limit
  double saturated_vertical_s = 0.0;  // |u_heave| at the vertical limit
  double saturated_rear_s = 0.0;      // a rear thruster (|u_yaw|, no surge) at its limit
};

// RMS and peak of output - setpoint, sample by sample; throws std::invalid_argument naming the
// first sample where either is not finite (a record without setpoints).
Tracking tracking(const std::vector<double>& output, const std::vector<double>& setpoint);

// From a record of run_closed_loop (its telemetry columns); throws std::invalid_argument for a
// record without rows or setpoints.
ScenarioMetrics scenario_metrics(const Record& r, const VehicleParams& p);

}  // namespace microrov::vehicle
