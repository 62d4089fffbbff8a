// What one vehicle of an ensemble is put through, with the gains under test: a heave step and a
// yaw step (for Tp, Ts and %OS against Section 5's specs), then Scenarios I and II (Figs 20-21),
// all nonlinear and closed loop at the vehicle's control rate with its sensors on. Metrics use the
// true state, except the yaw step's and Scenario I's heading error: on the heading the loop
// regulates (sample_run.cpp says why). A vehicle that cannot be trimmed, diverges or throws is a failed sample with the
// reason, never an error of the ensemble.
#pragma once

#include <cstdint>
#include <vector>

#include "microrov/control/specs.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/params.hpp"

namespace microrov::ensemble {

struct Gains {
  vehicle::PiGains heave = vehicle::paper_heave_mpa;
  vehicle::PiGains yaw = vehicle::paper_yaw_mpa;
  double heave_to_yaw_ff = 0.0;
};

struct Experiments {
  double depth_m = 1.0;        // both steps start trimmed here
  double heave_step_m = 0.5;   // 1.0 -> 1.5 m
  double yaw_step_rad = 0.5;   // 0 -> 0.5 rad at depth_m
  double step_horizon_s = 30.0;
  control::AxisSpecs heave = control::heave_specs;  // time-domain criteria only: margins are the
  control::AxisSpecs yaw = control::yaw_specs;      // linear analysis's (microrov robust)
  bool fast_step = true;  // integrate at vehicle::fast_step (metrics within 3e-5 of the 1 ms step)
};

// The vehicle as the experiments integrate it: its own parameters at vehicle::fast_step unless
// e.fast_step is false. What a sample written out for replay must carry.
vehicle::VehicleParams as_flown(const vehicle::VehicleParams& p, const Experiments& e);

enum class Failure { none, cannot_trim, diverged, error };
const char* to_string(Failure f);

struct StepMetrics {
  double peak_time_s = 0.0, overshoot_pct = 0.0, settling_time_s = 0.0;  // +inf: never reached
};

struct AxisPass {
  bool peak_time = false, overshoot = false, settling_time = false;
  bool all() const { return peak_time && overshoot && settling_time; }
};

struct SampleOutcome {
  std::size_t index = 0;
  std::uint64_t sensor_seed = 0;
  Failure failure = Failure::none;
  StepMetrics heave, yaw;
  double scenario1_yaw_peak_rad = 0.0, scenario1_yaw_rms_rad = 0.0;      // heading pushed off by the dives
  double scenario2_depth_peak_m = 0.0, scenario2_depth_rms_m = 0.0;      // depth pushed off by the turns
  double scenario1_saturated_s = 0.0, scenario2_saturated_s = 0.0;      // any thruster at its limit
  AxisPass heave_pass, yaw_pass;
  // The worst spec ratio, max(Tp / Tp_max, %OS / %OS_max, Ts / Ts_max) over both axes: above 1
  // fails a spec; +inf for a failed sample. What "worst sample" ranks by.
  double score = 0.0;
  bool completed() const { return failure == Failure::none; }
  bool all() const { return completed() && heave_pass.all() && yaw_pass.all(); }

  // A fixed-length vector of numbers and back, to gather outcomes from other processes.
  std::vector<double> to_numbers() const;
  static SampleOutcome from_numbers(const double* v);
  static constexpr std::size_t numbers = 23;
};

// The experiments on as_flown(p, e); `sensor_seed` seeds its sensors' noise.
SampleOutcome run_sample(const vehicle::VehicleParams& p, std::uint64_t sensor_seed, const Gains& g, const Experiments& e = {});

}  // namespace microrov::ensemble
