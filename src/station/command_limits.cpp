#include "microrov/station/command_limits.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "logic/params.hpp"

namespace microrov::station {

namespace {

// The index of a parameter in the firmware's table, or fw::param_count.
std::uint8_t param_index(const std::string& id) {
  if (id.empty() || id.size() > 16) return fw::param_count;
  char padded[16] = {};
  id.copy(padded, id.size());
  return fw::ParamStore::find(padded);
}

std::string range_error(const char* what, double v, double lo, double hi, const char* unit) {
  if (!std::isfinite(v)) return fmt::format("{} must be a finite number", what);
  if (v < lo || v > hi) return fmt::format("{} {:g} {} is outside {:g} .. {:g} {}", what, v, unit, lo, hi, unit);
  return {};
}

}  // namespace

double max_depth_setpoint_m() { return static_cast<double>(fw::param_info(fw::p_depth_max_m).max); }

std::string depth_setpoint_error(double depth_m) { return range_error("depth", depth_m, 0.0, max_depth_setpoint_m(), "m"); }

std::string yaw_setpoint_error(double yaw_rad) {
  const std::string why = range_error("yaw", yaw_rad, -max_yaw_setpoint_rad, max_yaw_setpoint_rad, "rad");
  return why.empty() || !std::isfinite(yaw_rad) ? why : why + " (a heading in degrees? yaw is in radians)";
}

std::string param_error(const std::string& id, double value) {
  const std::uint8_t i = param_index(id);
  if (i == fw::param_count) {
    std::string names;
    for (const std::string& n : param_names()) names += (names.empty() ? "" : ", ") + n;
    return fmt::format("'{}' is not a parameter of the vehicle (one of: {})", id, names);
  }
  const fw::ParamInfo p = fw::param_info(i);
  if (!std::isfinite(value)) return fmt::format("{} must be a finite number", id);
  const double lo = static_cast<double>(p.min), hi = static_cast<double>(p.max);
  if (value < lo || value > hi) return fmt::format("{} = {:g} is outside its range {:g} .. {:g}", id, value, lo, hi);
  // In range, so it converts to a float32; that is the value the vehicle would hold.
  const auto held = static_cast<float>(value);
  if (!fw::ParamStore::valid(i, held))
    return p.integer ? fmt::format("{} = {:g} must be a whole number", id, value)
                     : fmt::format("{} = {:g} is outside its range {:g} .. {:g} as a float32", id, value, lo, hi);
  return {};
}

std::vector<std::string> param_names() {
  std::vector<std::string> out;
  for (std::uint8_t i = 0; i < fw::param_count; ++i) {
    char id[16];
    fw::param_name(i, id);
    out.emplace_back(id, strnlen(id, sizeof id));
  }
  return out;
}

}  // namespace microrov::station
