#include "microrov/vehicle/config.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "config_fields.hpp"
#include "microrov/io/read_file.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::vehicle {

extern const char* const builtin_vehicle_config;  // generated from data/vehicle/microrov.toml

namespace {

using config_fields::Bound;
using config_fields::Field;
using config_fields::fields;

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
  t.erase("uncertainty");  // the distributions around this vehicle: uncertainty.cpp reads them
  apply(t, "", source, base);
  validate(base, source);
  return base;
}

}  // namespace

void validate(const VehicleParams& p, const std::string& source) {
  auto fail = [&](const std::string& key, const std::string& why) { throw ConfigError(source + ": key '" + key + "' " + why); };
  // A floor as well as the ceiling below: 1e-9 s is 2e7 RK4 steps per control period and a run
  // that never ends. 10 us resolves time constants a thousand times faster than a thruster's.
  constexpr double min_internal_step_s = 1e-5;
  if (!(p.internal_step_s >= min_internal_step_s))
    fail("simulation.internal_step_s", "must be at least " + num(min_internal_step_s) + " s (got " + num(p.internal_step_s) + ")");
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

std::string format_config(const VehicleParams& p, const std::string& comment) {
  std::ostringstream os;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) os << "# " << line << "\n";
  VehicleParams copy = p;
  std::string table;
  for (const auto& [key, f] : fields()) {  // sorted by key, so each table's keys are together
    const std::size_t dot = key.rfind('.');
    if (key.substr(0, dot) != table) {
      table = key.substr(0, dot);
      os << "\n[" << table << "]\n";
    }
    os << key.substr(dot + 1) << " = ";
    if (f.flag) {
      os << (f.flag(copy) ? "true" : "false");
    } else {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", f.number(copy));  // round-trips every double
      os << text;
      if (std::string(text).find_first_of(".en") == std::string::npos) os << ".0";  // a TOML float
    }
    os << "\n";
  }
  return os.str();
}

VehicleParams parse_config(const std::string& text, const std::string& source_name) {
  return parse_onto(default_params(), text, source_name);
}

VehicleParams load_config(const std::string& path) {
  std::string text;
  try {
    text = io::read_file(path);  // a directory or an unreadable file named, never read as empty
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  return parse_config(text, path);
}

}  // namespace microrov::vehicle
