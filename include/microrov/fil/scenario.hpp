// Scenario I or II flown by the real firmware: the harness plays the ground station
// (heartbeats at 1 Hz, PARAM_SET of the gains confirmed by PARAM_VALUE, arm, mode
// depth+heading, setpoints by the schedule) and records the telemetry columns of
// vehicle::telemetry_columns() at the control rate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "microrov/fil/cycle_probe.hpp"
#include "microrov/vehicle/record.hpp"
#include "microrov/vehicle/scenario.hpp"

namespace microrov::fil {

struct FilScenarioOptions {
  std::string elf;
  int scenario = 1;
  vehicle::PiGains heave = vehicle::paper_heave_mpa;
  vehicle::PiGains yaw = vehicle::paper_yaw_mpa;
  double heave_to_yaw_ff = 0.0;  // HV_FF
  double duration_s = 0.0;  // 0: the scenario's default
  std::uint64_t seed = 1;
};

struct FilScenarioResult {
  vehicle::Record record{vehicle::telemetry_columns()};
  CycleStats cycles;
  double emulated_s = 0.0;
  double wall_s = 0.0;
  int resets = 0;
  std::vector<std::string> statustext;
};

// Throws std::runtime_error when the firmware does not confirm the gains, arm or mode change.
FilScenarioResult run_fil_scenario(const FilScenarioOptions& opt);

// The firmware ELF the build produced (empty when the build had none).
std::string default_firmware_elf();

}  // namespace microrov::fil
