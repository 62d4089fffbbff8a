// The vehicle TOML's keys: each numeric field's member and physical bound, each switch's member.
// Private to vehicle: config reads and writes with it, uncertainty samples through it.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "microrov/vehicle/params.hpp"

namespace microrov::vehicle::config_fields {

enum class Bound { non_negative, positive, any };

struct Field {
  std::function<double&(VehicleParams&)> number;  // set for numeric fields
  std::function<bool&(VehicleParams&)> flag;      // set for booleans
  Bound bound = Bound::non_negative;
};

#define MICROROV_NUM(member, bound) Field{[](VehicleParams& p) -> double& { return p.member; }, nullptr, bound}
#define MICROROV_FLAG(member) Field{nullptr, [](VehicleParams& p) -> bool& { return p.member; }, Bound::any}

inline const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> f{
      {"rigid_body.mass_kg", MICROROV_NUM(mass_kg, Bound::positive)},
      {"rigid_body.added_mass_kg", MICROROV_NUM(added_mass_kg, Bound::non_negative)},
      {"rigid_body.yaw_inertia_kg_m2", MICROROV_NUM(yaw_inertia_kg_m2, Bound::positive)},
      {"rigid_body.added_yaw_inertia_kg_m2", MICROROV_NUM(added_yaw_inertia_kg_m2, Bound::non_negative)},
      {"rigid_body.thruster_arm_m", MICROROV_NUM(thruster_arm_m, Bound::positive)},
      {"heave.linear_drag_n_s_per_m", MICROROV_NUM(heave_linear_drag_n_s_per_m, Bound::non_negative)},
      {"heave.quadratic_drag_n_s2_per_m2", MICROROV_NUM(heave_quadratic_drag_n_s2_per_m2, Bound::non_negative)},
      {"heave.net_buoyancy_n", MICROROV_NUM(net_buoyancy_n, Bound::any)},
      {"yaw.linear_drag_n_m_s_per_rad", MICROROV_NUM(yaw_linear_drag_n_m_s_per_rad, Bound::non_negative)},
      {"yaw.quadratic_drag_n_m_s2_per_rad2", MICROROV_NUM(yaw_quadratic_drag_n_m_s2_per_rad2, Bound::non_negative)},
      {"yaw.heave_coupling_n_m_s_per_m", MICROROV_NUM(heave_yaw_coupling_n_m_s_per_m, Bound::any)},
      {"yaw.thruster_reaction_m", MICROROV_NUM(thruster_reaction_m, Bound::any)},
      {"yaw.thruster_spin_up_reaction_m_s", MICROROV_NUM(thruster_spin_up_reaction_m_s, Bound::any)},
      {"surge.added_mass_kg", MICROROV_NUM(surge_added_mass_kg, Bound::non_negative)},
      {"surge.linear_drag_n_s_per_m", MICROROV_NUM(surge_linear_drag_n_s_per_m, Bound::non_negative)},
      {"surge.quadratic_drag_n_s2_per_m2", MICROROV_NUM(surge_quadratic_drag_n_s2_per_m2, Bound::non_negative)},
      {"tether.twist_stiffness_n_m_per_rad", MICROROV_NUM(tether_twist_stiffness_n_m_per_rad, Bound::non_negative)},
      {"tether.depth_stiffness_n_per_m", MICROROV_NUM(tether_depth_stiffness_n_per_m, Bound::non_negative)},
      {"tether.depth_lag_s", MICROROV_NUM(tether_depth_lag_s, Bound::non_negative)},
      {"tether.quadratic_drag_n_s2_per_m3", MICROROV_NUM(tether_quadratic_drag_n_s2_per_m3, Bound::non_negative)},
      {"tether.surge_drag_n_s2_per_m3", MICROROV_NUM(tether_surge_drag_n_s2_per_m3, Bound::non_negative)},
      {"thrusters.vertical.gain_forward_n_per_unit", MICROROV_NUM(vertical.gain_forward_n_per_unit, Bound::positive)},
      {"thrusters.vertical.gain_reverse_n_per_unit", MICROROV_NUM(vertical.gain_reverse_n_per_unit, Bound::positive)},
      {"thrusters.vertical.dead_band_units", MICROROV_NUM(vertical.dead_band_units, Bound::non_negative)},
      {"thrusters.vertical.max_command_units", MICROROV_NUM(vertical.max_command_units, Bound::positive)},
      {"thrusters.vertical.time_constant_s", MICROROV_NUM(vertical.time_constant_s, Bound::non_negative)},
      {"thrusters.rear.gain_forward_n_per_unit", MICROROV_NUM(rear.gain_forward_n_per_unit, Bound::positive)},
      {"thrusters.rear.gain_reverse_n_per_unit", MICROROV_NUM(rear.gain_reverse_n_per_unit, Bound::positive)},
      {"thrusters.rear.dead_band_units", MICROROV_NUM(rear.dead_band_units, Bound::non_negative)},
      {"thrusters.rear.max_command_units", MICROROV_NUM(rear.max_command_units, Bound::positive)},
      {"thrusters.rear.time_constant_s", MICROROV_NUM(rear.time_constant_s, Bound::non_negative)},
      {"sensors.depth.enabled", MICROROV_FLAG(depth_sensor.enabled)},
      {"sensors.depth.noise_std_m", MICROROV_NUM(depth_sensor.noise_std_m, Bound::non_negative)},
      {"sensors.depth.quantization_m", MICROROV_NUM(depth_sensor.quantization_m, Bound::non_negative)},
      {"sensors.depth.rate_hz", MICROROV_NUM(depth_sensor.rate_hz, Bound::positive)},
      {"sensors.gyro.enabled", MICROROV_FLAG(gyro.enabled)},
      {"sensors.gyro.noise_std_rad_s", MICROROV_NUM(gyro.noise_std_rad_s, Bound::non_negative)},
      {"sensors.gyro.bias_initial_rad_s", MICROROV_NUM(gyro.bias_initial_rad_s, Bound::any)},
      {"sensors.gyro.bias_walk_rad_s_per_sqrt_s", MICROROV_NUM(gyro.bias_walk_rad_s_per_sqrt_s, Bound::non_negative)},
      {"sensors.gyro.rate_hz", MICROROV_NUM(gyro.rate_hz, Bound::positive)},
      {"simulation.internal_step_s", MICROROV_NUM(internal_step_s, Bound::positive)},
      {"simulation.control_rate_hz", MICROROV_NUM(control_rate_hz, Bound::positive)},
  };
  return f;
}

#undef MICROROV_NUM
#undef MICROROV_FLAG

}  // namespace microrov::vehicle::config_fields
