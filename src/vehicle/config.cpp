#include "microrov/vehicle/config.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "microrov/vehicle/simulator.hpp"

namespace microrov::vehicle {

extern const char* const builtin_vehicle_config;  // generated from data/vehicle/microrov.toml

namespace {

enum class Bound { non_negative, positive, any };

struct Field {
  std::function<double&(VehicleParams&)> number;  // set for numeric fields
  std::function<bool&(VehicleParams&)> flag;      // set for booleans
  Bound bound = Bound::non_negative;
};

#define MICROROV_NUM(member, bound) Field{[](VehicleParams& p) -> double& { return p.member; }, nullptr, bound}
#define MICROROV_FLAG(member) Field{nullptr, [](VehicleParams& p) -> bool& { return p.member; }, Bound::any}

const std::map<std::string, Field>& fields() {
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

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string where(const std::string& source, const toml::node& n) {
  std::ostringstream os;
  os << source;
  if (n.source().begin.line > 0) os << ":" << n.source().begin.line;
  return os.str();
}

void apply(const toml::table& table, const std::string& prefix, const std::string& source, VehicleParams& p) {
  for (const auto& [key, node] : table) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table()) {
      apply(*sub, path, source, p);
      continue;
    }
    const auto it = fields().find(path);
    if (it == fields().end())
      throw ConfigError(where(source, node) + ": unknown key '" + path +
                        "' (units are part of the key names; see data/vehicle/microrov.toml)");
    const Field& f = it->second;
    if (f.flag) {
      const auto v = node.value<bool>();
      if (!v || !node.is_boolean()) throw ConfigError(where(source, node) + ": key '" + path + "' must be true or false");
      f.flag(p) = *v;
      continue;
    }
    if (!node.is_number()) throw ConfigError(where(source, node) + ": key '" + path + "' must be a number");
    const double v = *node.value<double>();
    if (!std::isfinite(v)) throw ConfigError(where(source, node) + ": key '" + path + "' must be finite");
    if (f.bound == Bound::positive && !(v > 0.0))
      throw ConfigError(where(source, node) + ": key '" + path + "' must be positive (got " + num(v) + ")");
    if (f.bound == Bound::non_negative && v < 0.0)
      throw ConfigError(where(source, node) + ": key '" + path + "' must not be negative (got " + num(v) + ")");
    f.number(p) = v;
  }
}

VehicleParams parse_onto(VehicleParams base, const std::string& text, const std::string& source) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ": " << e.description();
    throw ConfigError(os.str());
  }
  apply(t, "", source, base);
  validate(base, source);
  return base;
}

}  // namespace

void validate(const VehicleParams& p, const std::string& source) {
  auto fail = [&](const std::string& key, const std::string& why) { throw ConfigError(source + ": key '" + key + "' " + why); };
  if (!(p.internal_step_s <= max_internal_step(p) * (1.0 + 1e-9)))
    fail("simulation.internal_step_s", "must be at most half the fastest time constant of the model (" + num(max_internal_step(p)) +
                                           " s here) for RK4 to resolve it");
  const double control_period = 1.0 / p.control_rate_hz;
  const double ratio = control_period / p.internal_step_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio || ratio < 1.0 - 1e-9)
    fail("simulation.control_rate_hz", "must give a control period that is a whole number of internal steps");
  if (p.vertical.dead_band_units >= p.vertical.max_command_units)
    fail("thrusters.vertical.dead_band_units", "must be below max_command_units");
  if (p.rear.dead_band_units >= p.rear.max_command_units) fail("thrusters.rear.dead_band_units", "must be below max_command_units");
  const double max_rate = 1.0 / p.internal_step_s * (1.0 + 1e-9);
  if (p.depth_sensor.rate_hz > max_rate) fail("sensors.depth.rate_hz", "must not exceed the internal step rate");
  if (p.gyro.rate_hz > max_rate) fail("sensors.gyro.rate_hz", "must not exceed the internal step rate");
}

const std::string& default_config_text() {
  static const std::string text(builtin_vehicle_config);
  return text;
}

const VehicleParams& default_params() {
  static const VehicleParams p = parse_onto(VehicleParams{}, default_config_text(), "<built-in microrov.toml>");
  return p;
}

std::map<std::string, double> flatten(const VehicleParams& p) {
  VehicleParams copy = p;
  std::map<std::string, double> out;
  for (const auto& [key, f] : fields()) out[key] = f.flag ? (f.flag(copy) ? 1.0 : 0.0) : f.number(copy);
  return out;
}

VehicleParams parse_config(const std::string& text, const std::string& source_name) {
  return parse_onto(default_params(), text, source_name);
}

VehicleParams load_config(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ConfigError(path + ": cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_config(ss.str(), path);
}

}  // namespace microrov::vehicle
