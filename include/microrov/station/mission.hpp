// Missions: a TOML file of steps the station runs in order, headless; read in mission.cpp, run
// in mission_run.cpp. The grammar (every action and key, with its type, unit, default and an
// example) is in docs/station.md, "Mission grammar"; allowed_keys() in mission.cpp is its list of
// keys. A step fails when the vehicle refuses it, does not confirm it, or a wait times out; the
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
  double tolerance = 0.05, timeout_s = 30.0;
  link::Mode mode = link::Mode::manual;
  std::string name, file;
  double value = 0.0;
  std::optional<std::pair<double, double>> heave_gains, yaw_gains;
  std::optional<double> ff;
  int profile = 0, axis = 0;  // EXP_PROFILE, EXP_AXIS
  double amplitude = 100.0, step_s = 1.0, seed = 1.0;
  double duration_s = 60.0;  // wait, experiment, leg
  // survey steps
  std::optional<double> heading_deg;
  double surge = 0.5, turn_tolerance_deg = 5.0, turn_timeout_s = 30.0, settle_s = 3.0;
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

// Throws std::runtime_error "FILE:LINE: ..." for a malformed mission or gains file, "FILE: cannot
// open for reading" for a missing one.
Mission load_mission(const std::string& path);
// The same for a mission's text, path naming it in messages (and the base of relative files).
Mission parse_mission(const std::string& text, const std::string& path);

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
