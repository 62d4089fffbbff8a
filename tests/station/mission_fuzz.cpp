// libFuzzer entry point for the mission parser (built with clang only, see CMakeLists.txt).
// Whatever the text, parse_mission either returns a mission every step of which keeps the
// station's ranges and bounds, or throws std::runtime_error with a message that begins with the
// mission's name. Any other exception, a crash or a hang is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "microrov/station/command_limits.hpp"
#include "microrov/station/mission.hpp"

namespace {

namespace station = microrov::station;

const std::string path = "fuzz/mission.toml";

bool within_a_day(double s) { return std::isfinite(s) && s <= 86400.0; }

void check(const station::Mission& m) {
  if (m.steps.empty()) __builtin_trap();
  for (const station::MissionStep& s : m.steps) {
    if (s.line < 1) __builtin_trap();
    if (s.at && !(*s.at >= 0.0 && within_a_day(*s.at))) __builtin_trap();
    if (s.depth && !station::depth_setpoint_error(*s.depth).empty()) __builtin_trap();
    if (s.yaw && !station::yaw_setpoint_error(*s.yaw).empty()) __builtin_trap();
    if (s.heading_deg && !(std::abs(*s.heading_deg) <= 360.0)) __builtin_trap();
    for (double t : {s.timeout_s, s.duration_s, s.turn_timeout_s, s.settle_s, s.dwell_s})
      if (!(t >= 0.0 && within_a_day(t))) __builtin_trap();
    if (s.action == "param" && !station::param_error(s.name, s.value).empty()) __builtin_trap();
    if (s.heave_gains && !station::param_error("HV_KP", s.heave_gains->first).empty()) __builtin_trap();
    if (s.yaw_gains && !station::param_error("YAW_KI", s.yaw_gains->second).empty()) __builtin_trap();
    if (s.ff && !station::param_error("HV_FF", *s.ff).empty()) __builtin_trap();
    if (s.action == "experiment" && !station::param_error("EXP_DUR_S", s.duration_s).empty()) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(station::parse_mission(text, path));
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path, 0) != 0) __builtin_trap();
  }
  return 0;
}
