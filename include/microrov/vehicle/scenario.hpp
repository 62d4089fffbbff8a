// The experiments of the paper on any Plant: open-loop multistep excitation for identification
// (Fig 5), Scenario I (heave steps, yaw regulated to 0, Fig 20) and Scenario II (yaw steps, heave
// held, Fig 21) with the heave and yaw PI loops closed at the control rate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "microrov/excitation/signals.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/plant.hpp"
#include "microrov/vehicle/record.hpp"

namespace microrov::vehicle {

enum class Axis { heave, yaw };

struct OpenLoopOptions {
  Axis axis = Axis::heave;
  double depth_m = 1.0;        // trim depth the experiment starts from
  excitation::MultistepOptions excitation;  // duration, amplitude (paper units), holds, seed
};

// A setpoint that steps through values at given times (the first applies from t = 0).
struct SetpointSchedule {
  std::vector<double> times_s;
  std::vector<double> values;
  double at(double t) const;
};

struct ClosedLoopOptions {
  int scenario = 1;  // 1 or 2
  PiGains heave = paper_heave_mpa;
  PiGains yaw = paper_yaw_mpa;
  double duration_s = 0.0;  // 0: the schedule's default
  SetpointSchedule depth;   // empty: the scenario's default
  SetpointSchedule yaw_sp;
  // u_yaw += heave_to_yaw_ff * u_heave (control::MimoController): 0 is the paper's controller.
  double heave_to_yaw_ff = 0.0;
};

// Default schedules: Scenario I steps the depth 0.5 -> 1.0 -> 1.5 -> 1.0 -> 0.5 m every 25 s
// with yaw held at 0; Scenario II steps the yaw 0 -> 0.5 -> 1.0 -> 0.5 -> 0 rad every 20 s at 1 m.
ClosedLoopOptions default_scenario(int scenario);

// The identification experiment of Fig 5: 150 s of multistep thrust around trim at 1 m, 40 units
// on heave or 20 on yaw, steps on a 0.1 s grid so that the 50 Hz record can be down-sampled to
// the identification rate (docs/identification.md) without moving a step.
OpenLoopOptions default_open_loop(Axis axis, std::uint64_t seed);

// Each experiment first settles the plant at its starting depth (and yaw).
Record run_open_loop(Plant& plant, const VehicleParams& p, const OpenLoopOptions& opt);
Record run_closed_loop(Plant& plant, const VehicleParams& p, const ClosedLoopOptions& opt);

}  // namespace microrov::vehicle
