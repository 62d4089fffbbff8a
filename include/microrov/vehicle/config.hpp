// Vehicle configuration files (TOML). Units are part of the key names (mass_kg, rate_hz, ...), so
// a value in another unit is an unknown key rather than a silent error.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

#include "microrov/vehicle/params.hpp"

namespace microrov::vehicle {

// A bad configuration: the message names the file, line and key.
struct ConfigError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The built-in MicroROV (data/vehicle/microrov.toml, compiled in).
const VehicleParams& default_params();
const std::string& default_config_text();

// Reads a whole configuration. Every key must be known; absent keys keep the built-in defaults.
// source_name is used in messages (a path, or "<built-in>").
VehicleParams parse_config(const std::string& text, const std::string& source_name);
VehicleParams load_config(const std::string& path);

// A complete vehicle TOML of p: every key, each number to 17 significant digits, so that
// parse_config gives p back bit for bit. Each line of `comment` becomes a leading # line.
std::string format_config(const VehicleParams& p, const std::string& comment = "");

// Every field by its key ("rigid_body.mass_kg" -> 1.68); booleans as 0/1. For records' metadata.
std::map<std::string, double> flatten(const VehicleParams& p);

// Checks ranges across the whole parameter set (positive masses, rates, steps...); throws
// ConfigError naming the key. parse_config calls it.
void validate(const VehicleParams& p, const std::string& source_name);

}  // namespace microrov::vehicle
