// What the station may command the vehicle, in one place: the depth and yaw setpoints and every
// parameter's range, the latter read from the firmware's own table (firmware/logic/params.hpp).
// Every path that sends one (CLI options, missions, dashboard commands, gains files) checks here
// first: the vehicle refuses or clamps what is out of range, and the operator should read why
// before it is sent, not find the vehicle doing something else.
#pragma once

#include <string>
#include <vector>

namespace microrov::station {

// 0 .. the largest DEPTH_MAX_M the vehicle takes.
double max_depth_setpoint_m();
// One turn either way: a heading given in degrees by mistake (90) is refused, not wrapped.
constexpr double max_yaw_setpoint_rad = 6.283185307179586;

// Each returns "" when the vehicle can take the value, else why not ("yaw 90 rad is outside
// -6.283 .. 6.283 rad (a heading in degrees?)"); the caller adds the file, line, key or option.
std::string depth_setpoint_error(double depth_m);
std::string yaw_setpoint_error(double yaw_rad);
// The vehicle's parameter `id` set to `value`: a known name, a finite value within its range as
// the float32 PARAM_SET carries it, a whole number for an integer parameter.
std::string param_error(const std::string& id, double value);

// The vehicle's parameter names, in its order.
std::vector<std::string> param_names();

}  // namespace microrov::station
