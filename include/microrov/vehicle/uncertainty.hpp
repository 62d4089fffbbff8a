// Uncertain vehicles: a distribution for each uncertain physical parameter (the [uncertainty]
// table of a vehicle TOML, or the built-in MicroROV's), and seeded ensembles of complete vehicles
// drawn from them. A sample is fixed by (seed, ensemble size, index) on every machine and for any
// split of the ensemble over processes: the random numbers come from splitmix64 and the inverse
// normal CDF here, never from the standard library's implementation-defined distributions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "microrov/vehicle/params.hpp"

namespace microrov::vehicle {

// One uncertain parameter, resolved against the nominal vehicle: uniform on [lo, hi], or normal
// around the nominal value truncated to [lo, hi] (mean -+ truncate_sigma sigma).
struct ParameterDistribution {
  enum class Kind { uniform, normal };
  std::string key;  // as in the vehicle TOML: "rigid_body.mass_kg"
  Kind kind = Kind::uniform;
  double nominal = 0.0;
  double lo = 0.0, hi = 0.0;   // the support
  double sigma = 0.0;          // normal only
  int line = 0;                // where it was declared (0: built in)
  // The value at probability u in [0, 1] (the inverse CDF, so stratified u stay stratified).
  double quantile(double u) const;
};

enum class Sampling { latin_hypercube, monte_carlo };
const char* to_string(Sampling s);

struct Uncertainty {
  std::vector<ParameterDistribution> parameters;  // sorted by key
  Sampling sampling = Sampling::latin_hypercube;
  std::string source;  // a path or "<built-in microrov.toml>"
  bool declared = false;  // the source has an [uncertainty] table
};

// The [uncertainty] table of a vehicle TOML (docs/uncertainty.md gives the grammar); no table
// gives no parameters. Percentages and sigmas are taken relative to `nominal`. Throws ConfigError
// naming file:line and key for an unknown parameter, a parameter that cannot be uncertain
// (switches, rates, the integration step), a negative, NaN or empty range, or a distribution whose
// support leaves the parameter's physical range (a mass that could reach zero, a dead band that
// could reach the command limit).
Uncertainty parse_uncertainty(const std::string& text, const std::string& source_name, const VehicleParams& nominal);
Uncertainty load_uncertainty(const std::string& path, const VehicleParams& nominal);
// The built-in MicroROV's table (data/vehicle/microrov.toml) applied to `nominal`.
Uncertainty default_uncertainty(const VehicleParams& nominal);

// The points of an ensemble in the unit cube: size x dimension, row-major. Latin hypercube: each
// parameter's N values fall one in each of the N equal-probability strata.
struct EnsembleDesign {
  std::uint64_t seed = 1;
  std::size_t size = 0;
  std::size_t dimension = 0;
  Sampling sampling = Sampling::latin_hypercube;
  std::vector<double> unit;
  const double* row(std::size_t i) const { return unit.data() + i * dimension; }
};
EnsembleDesign design(const Uncertainty& u, std::size_t size, std::uint64_t seed);

// One vehicle of an ensemble: the nominal with the uncertain parameters set, and the seed of its
// sensors' noise.
struct VehicleSample {
  std::size_t index = 0;
  std::uint64_t sensor_seed = 0;
  std::vector<double> values;  // of Uncertainty::parameters, in order
  VehicleParams params;
};
VehicleSample sample(const VehicleParams& nominal, const Uncertainty& u, const EnsembleDesign& d, std::size_t index);

// The parameter's value in a vehicle, and a copy with it changed (keys as in the TOML).
double parameter(const VehicleParams& p, const std::string& key);
VehicleParams with_parameter(VehicleParams p, const std::string& key, double value);

// splitmix64: the ensemble's only random source (a bijection of 64-bit words, so counters and
// seeds give independent-looking, exactly reproducible streams).
std::uint64_t splitmix64(std::uint64_t x);
// The standard normal quantile (Acklam's rational approximation with one Halley refinement on
// erfc: relative error below 1e-15 over (0, 1)).
double normal_quantile(double p);

}  // namespace microrov::vehicle
