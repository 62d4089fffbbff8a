// Missions: a TOML file of steps the station runs in order, headless. Each [[step]] has an
// `action` and, optionally, `at` (seconds from the mission's start: the step waits until then).
//
//   action = "arm" | "disarm"
//   action = "mode"        mode = "manual" | "depth_hold" | "heading_hold" | "depth_heading_hold"
//   action = "setpoint"    depth = m, yaw = rad (either or both; re-sent every second)
//   action = "wait"        seconds = s
//   action = "wait_until"  depth = m or yaw = rad, tolerance = (0.05), timeout = s (30)
//   action = "param"       name = "HV_FF", value = x (confirmed by PARAM_VALUE)
//   action = "gains"       heave = [kp, ki] or heave = "tune.json" (a `microrov tune --json`
//                          result), yaw likewise, ff = k (each optional)
//   action = "experiment"  profile = "multistep" | "prbs", axis = "heave" | "yaw", amplitude,
//                          step_s, duration_s, seed: EXP_* by PARAM_SET, then the experiment
//                          mode; the step ends when the vehicle is back in manual
//   action = "save_params" file = "params.json" (every parameter, read back)
//
// Survey steps (they engage depth+heading hold when the vehicle is in another mode):
//   action = "surge"       surge = -1 .. 1 (MANUAL_CONTROL x / 1000: the rear pair's common
//                          mode as a fraction of full; re-sent every second)
//   action = "leg"         heading_deg = from North, duration_s, surge (0.5), depth = m (default:
//                          the depth setpoint in force), turn_tolerance_deg (5), settle_s (3),
//                          turn_timeout (30): turns on the spot to the heading and depth, waits
//                          until both have stayed within turn_tolerance_deg and 5 cm for
//                          settle_s, runs at the surge for duration_s, then stops the surge
//   action = "profile"     from = m, to = m, step = m (0.2), dwell_s (10), tolerance (0.05),
//                          timeout (30 per level), heading_deg (default: the one in force): a
//                          vertical cast in depth steps, holding each level for dwell_s
//
// A step fails when the vehicle refuses it, does not confirm it, or a wait_until times out; the
// mission then stops there. Relative file names are taken from the mission file's directory.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "microrov/link/messages.hpp"

namespace microrov::station {

class Station;

struct MissionStep {
  std::string action;
  int line = 0;  // in the mission file, for messages
  std::optional<double> at;
  std::optional<double> depth, yaw;
  double seconds = 0.0, tolerance = 0.05, timeout = 30.0;
  link::Mode mode = link::Mode::manual;
  std::string name, file;
  double value = 0.0;
  std::optional<std::pair<double, double>> heave_gains, yaw_gains;
  std::optional<double> ff;
  int profile = 0, axis = 0;  // EXP_PROFILE, EXP_AXIS
  double amplitude = 100.0, step_s = 1.0, duration_s = 60.0, seed = 1.0;
  // survey steps
  std::optional<double> heading_deg;
  double surge = 0.5, turn_tolerance_deg = 5.0, turn_timeout = 30.0, settle_s = 3.0;
  double from = 0.0, to = 0.0, step = 0.2, dwell_s = 10.0;
};

struct Mission {
  std::string name;
  std::string path;
  std::vector<MissionStep> steps;
  // "FILE:LINE: ..." for what loads but deserves a look (a deprecated key, gains a design
  // could not make meet its specs); the caller shows them.
  std::vector<std::string> warnings;
};

// Throws std::runtime_error "FILE:LINE: ..." for a malformed mission or gains file.
Mission load_mission(const std::string& path);

struct MissionResult {
  bool completed = false;
  std::size_t steps_done = 0;
  std::string failure;  // "FILE:LINE: step 'mode': ..." when not completed
  double duration_s = 0.0;
};

// stop: checked every loop period; true ends the mission as failed ("stopped"). progress: told
// the step about to run (0-based) before each step.
MissionResult run_mission(Station& station, const Mission& m, const std::function<bool()>& stop = {},
                          const std::function<void(std::size_t)>& progress = {});

}  // namespace microrov::station
