// Scenario I or II flown by the real firmware in the emulator, with the ground station (Station
// over a FilTransport) as the pilot: heartbeats at 1 Hz, the gains by confirmed PARAM_SET, arm,
// hold at the trim with the sticks, depth+heading hold, setpoints by the schedule; the telemetry
// columns of vehicle::telemetry_columns() recorded at the control rate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "microrov/fil/cycle_probe.hpp"
#include "microrov/vehicle/record.hpp"
#include "microrov/vehicle/scenario.hpp"

namespace microrov::station {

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
  fil::CycleStats cycles;
  double emulated_s = 0.0;
  double wall_s = 0.0;
  int resets = 0;
  std::vector<std::string> statustext;
};

// Throws std::runtime_error naming the ELF when the firmware does not answer, or does not
// confirm the gains, the arming or the mode change.
FilScenarioResult run_fil_scenario(const FilScenarioOptions& opt);

}  // namespace microrov::station
