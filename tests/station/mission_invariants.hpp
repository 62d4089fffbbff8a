// What every mission the parser accepts keeps, whatever its text: checked by the fuzz target
// (mission_fuzz.cpp) and the soak test (mission_soak_test.cpp).
#pragma once

#include <cmath>
#include <string>

#include "microrov/station/command_limits.hpp"
#include "microrov/station/mission.hpp"

namespace microrov::station {

// "" when every step keeps the station's ranges and bounds, else the first value that does not.
inline std::string mission_violation(const Mission& m) {
  auto day = [](double s) { return s >= 0.0 && s <= 86400.0; };  // false for NaN
  if (m.steps.empty()) return "no steps";
  for (const MissionStep& s : m.steps) {
    const std::string at = "line " + std::to_string(s.line) + ": ";
    if (s.line < 1) return at + "no line";
    if (s.at && !day(*s.at)) return at + "at";
    if (s.depth && !depth_setpoint_error(*s.depth).empty()) return at + "depth";
    if (s.yaw && !yaw_setpoint_error(*s.yaw).empty()) return at + "yaw";
    if (s.heading_deg && !(std::abs(*s.heading_deg) <= 360.0)) return at + "heading_deg";
    for (double t : {s.timeout_s, s.duration_s, s.turn_timeout_s, s.settle_s, s.dwell_s})
      if (!day(t)) return at + "a span of time";
    if (s.action == "param" && !param_error(s.name, s.value).empty()) return at + "param";
    if (s.heave_gains && !(param_error("HV_KP", s.heave_gains->first) + param_error("HV_KI", s.heave_gains->second)).empty())
      return at + "heave gains";
    if (s.yaw_gains && !(param_error("YAW_KP", s.yaw_gains->first) + param_error("YAW_KI", s.yaw_gains->second)).empty())
      return at + "yaw gains";
    if (s.ff && !param_error("HV_FF", *s.ff).empty()) return at + "ff";
    if (s.action == "experiment" && !(param_error("EXP_AMP", s.amplitude) + param_error("EXP_STEP_S", s.step_s) +
                                      param_error("EXP_DUR_S", s.duration_s) + param_error("EXP_SEED", s.seed)).empty())
      return at + "experiment";
  }
  return {};
}

}  // namespace microrov::station
