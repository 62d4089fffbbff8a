#include "microrov/vehicle/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "config_fields.hpp"
#include "microrov/io/read_file.hpp"
#include "microrov/vehicle/config.hpp"

namespace microrov::vehicle {

namespace {

using config_fields::Bound;
using config_fields::fields;

constexpr double default_truncation = 3.0;  // normals are cut at 3 sigma: a sample is never an outlier vehicle

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string where(const std::string& source, const toml::node& n) {
  return n.source().begin.line > 0 ? source + ":" + std::to_string(n.source().begin.line) : source;
}

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Parameters that configure the simulation or the sensors' wiring rather than the vehicle's physics.
bool can_be_uncertain(const std::string& key, const config_fields::Field& f) {
  if (f.flag) return false;
  if (key.rfind("simulation.", 0) == 0) return false;
  return key.size() < 8 || key.compare(key.size() - 8, 8, ".rate_hz") != 0;
}

// A number, or a two-element array [lo, hi] of numbers.
bool read_pair(const toml::node& n, double& lo, double& hi) {
  if (n.is_number()) {
    lo = -*n.value<double>();
    hi = -lo;
    return true;
  }
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number()) return false;
  lo = *(*a)[0].value<double>();
  hi = *(*a)[1].value<double>();
  return true;
}

struct Reader {
  const std::string& source;
  const VehicleParams& nominal;
  Uncertainty& out;

  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& why) const {
    throw ConfigError(where(source, n) + ": key 'uncertainty." + key + "' " + why);
  }

  static bool is_distribution(const toml::table& t) {
    for (const char* k : {"uniform_pct", "uniform", "range", "normal_pct", "normal", "fixed"})
      if (t.contains(k)) return true;
    return false;
  }

  void walk(const toml::table& table, const std::string& prefix) {
    for (const auto& [k, node] : table) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (prefix.empty() && key == "sampling") {
        const auto s = node.value<std::string>();
        if (s && *s == "latin_hypercube") out.sampling = Sampling::latin_hypercube;
        else if (s && *s == "monte_carlo") out.sampling = Sampling::monte_carlo;
        else throw ConfigError(where(source, node) + ": key 'uncertainty.sampling' must be \"latin_hypercube\" or \"monte_carlo\"");
        continue;
      }
      const toml::table* sub = node.as_table();
      if (!sub) fail(node, key, "must be a distribution, e.g. { uniform_pct = 10 } (docs/uncertainty.md)");
      if (is_distribution(*sub)) {
        leaf(*sub, key);
      } else {
        walk(*sub, key);
      }
    }
  }

  void leaf(const toml::table& t, const std::string& key) {
    const auto it = fields().find(key);
    if (it == fields().end()) fail(t, key, "names no vehicle parameter (the keys are those of data/vehicle/microrov.toml)");
    if (!can_be_uncertain(key, it->second)) fail(t, key, "cannot be uncertain: it configures the simulation, not the vehicle");
    for (const auto& [k, node] : t) {
      const std::string name(k.str());
      if (name != "uniform_pct" && name != "uniform" && name != "range" && name != "normal_pct" && name != "normal" &&
          name != "fixed" && name != "truncate_sigma")
        fail(node, key, "has an unknown field '" + name + "' (uniform_pct, uniform, range, normal_pct, normal, fixed, truncate_sigma)");
    }
    int kinds = 0;
    for (const char* k : {"uniform_pct", "uniform", "range", "normal_pct", "normal", "fixed"}) kinds += t.contains(k) ? 1 : 0;
    if (kinds != 1) fail(t, key, "must give exactly one of uniform_pct, uniform, range, normal_pct, normal, fixed");

    ParameterDistribution d;
    d.key = key;
    d.line = static_cast<int>(t.source().begin.line);
    d.nominal = parameter(nominal, key);
    const double scale = std::abs(d.nominal) / 100.0;
    auto finite = [&](const toml::node& n, double v, const char* what) {
      if (!std::isfinite(v)) fail(n, key, std::string(what) + " must be finite");
    };
    if (const toml::node* n = t.get("fixed")) {
      if (!n->is_boolean() || !*n->value<bool>()) fail(*n, key, "fixed must be true (omit the key to keep it fixed too)");
      return;
    }
    if (t.contains("truncate_sigma") && !t.contains("normal") && !t.contains("normal_pct"))
      fail(*t.get("truncate_sigma"), key, "truncate_sigma applies to normal and normal_pct only");
    double lo = 0.0, hi = 0.0;
    if (const toml::node* pct = t.get("uniform_pct")) {
      if (!read_pair(*pct, lo, hi)) fail(*pct, key, "uniform_pct must be a number P (+-P %) or [LO, HI] in %");
      finite(*pct, lo, "uniform_pct");
      finite(*pct, hi, "uniform_pct");
      if (pct->is_number() && hi < 0.0) fail(*pct, key, "uniform_pct must not be negative (got " + num(hi) + ")");
      if (scale == 0.0) fail(*pct, key, "is 0 in the vehicle: a percentage of it is no range; give uniform or range in its units");
      d.lo = d.nominal + lo * scale;
      d.hi = d.nominal + hi * scale;
    } else if (const toml::node* half = t.get("uniform")) {
      if (!half->is_number()) fail(*half, key, "uniform must be a number A (+-A in the key's units)");
      const double a = *half->value<double>();
      finite(*half, a, "uniform");
      if (a < 0.0) fail(*half, key, "uniform must not be negative (got " + num(a) + ")");
      d.lo = d.nominal - a;
      d.hi = d.nominal + a;
    } else if (const toml::node* bounds = t.get("range")) {
      if (!read_pair(*bounds, lo, hi) || bounds->is_number()) fail(*bounds, key, "range must be [LO, HI] in the key's units");
      finite(*bounds, lo, "range");
      finite(*bounds, hi, "range");
      d.lo = lo;
      d.hi = hi;
    } else {
      const toml::node* sd = t.get("normal_pct") ? t.get("normal_pct") : t.get("normal");
      if (!sd->is_number()) fail(*sd, key, "normal and normal_pct must be a number (the standard deviation)");
      const double s = *sd->value<double>();
      finite(*sd, s, "the standard deviation");
      if (s < 0.0) fail(*sd, key, "the standard deviation must not be negative (got " + num(s) + ")");
      if (t.contains("normal_pct") && scale == 0.0)
        fail(*sd, key, "is 0 in the vehicle: a percentage of it is no deviation; give normal in its units");
      double k = default_truncation;
      if (const toml::node* tr = t.get("truncate_sigma")) {
        if (!tr->is_number() || !(*tr->value<double>() >= 1.0 && *tr->value<double>() <= 6.0))
          fail(*tr, key, "truncate_sigma must be a number in [1, 6]");
        k = *tr->value<double>();
      }
      d.kind = ParameterDistribution::Kind::normal;
      d.sigma = t.contains("normal_pct") ? s * scale : s;
      d.lo = d.nominal - k * d.sigma;
      d.hi = d.nominal + k * d.sigma;
    }
    if (!(d.lo <= d.hi)) fail(t, key, "has an empty range [" + num(d.lo) + ", " + num(d.hi) + "]");
    const Bound b = it->second.bound;
    // Coefficients that are positive in the vehicle stay positive in every sample: a mass, a drag,
    // a gain or a lag of zero or below is another machine, not an uncertain one.
    if ((b == Bound::positive || (b == Bound::non_negative && d.nominal > 0.0)) && !(d.lo > 0.0))
      fail(t, key, "can produce a non-physical vehicle: its range reaches " + num(d.lo) + " (it must stay above 0)");
    if (b == Bound::non_negative && !(d.lo >= 0.0))
      fail(t, key, "can produce a non-physical vehicle: its range reaches " + num(d.lo) + " (it must not be negative)");
    if (d.hi > d.lo || d.kind == ParameterDistribution::Kind::normal) out.parameters.push_back(d);
  }
};

// The dead band must stay below the command limit in every sample.
void check_dead_bands(const Uncertainty& u, const VehicleParams& nominal, const std::string& source) {
  for (const char* thruster : {"vertical", "rear"}) {
    const std::string band = std::string("thrusters.") + thruster + ".dead_band_units";
    const std::string limit = std::string("thrusters.") + thruster + ".max_command_units";
    double band_hi = parameter(nominal, band), limit_lo = parameter(nominal, limit);
    int line = 0;
    for (const ParameterDistribution& d : u.parameters) {
      if (d.key == band) band_hi = d.hi, line = d.line;
      if (d.key == limit) limit_lo = d.lo, line = line ? line : d.line;
    }
    if (band_hi >= limit_lo)
      throw ConfigError(source + (line ? ":" + std::to_string(line) : "") + ": key 'uncertainty." + band +
                        "' can produce a non-physical vehicle: the dead band reaches the command limit (" + num(band_hi) +
                        " >= " + num(limit_lo) + ")");
  }
}

// Counter-based uniform numbers in (0, 1): the (a, b)-th draw of a seed's stream.
double unit(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  const std::uint64_t x = splitmix64(splitmix64(splitmix64(seed) + a) + b);
  return (static_cast<double>(x >> 11) + 0.5) * 0x1.0p-53;
}

// A uniform integer in [0, n) from a 64-bit word (the modulo's bias is below n / 2^64).
std::size_t bounded(std::uint64_t x, std::size_t n) { return static_cast<std::size_t>(x % n); }

}  // namespace

const char* to_string(Sampling s) { return s == Sampling::latin_hypercube ? "latin_hypercube" : "monte_carlo"; }

double ParameterDistribution::quantile(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  if (kind == Kind::uniform || sigma == 0.0) return hi > lo ? lo + u * (hi - lo) : nominal;
  const double pa = standard_normal_cdf((lo - nominal) / sigma), pb = standard_normal_cdf((hi - nominal) / sigma);
  const double p = std::clamp(pa + u * (pb - pa), pa, pb);
  return std::clamp(nominal + sigma * normal_quantile(std::clamp(p, 1e-300, 1.0 - 1e-16)), lo, hi);
}

Uncertainty parse_uncertainty(const std::string& text, const std::string& source_name, const VehicleParams& nominal) {
  toml::table t;
  try {
    t = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  Uncertainty u;
  u.source = source_name;
  if (const toml::node* n = t.get("uncertainty")) {
    const toml::table* table = n->as_table();
    if (!table) throw ConfigError(where(source_name, *n) + ": key 'uncertainty' must be a table");
    u.declared = true;
    Reader{source_name, nominal, u}.walk(*table, "");
  }
  std::sort(u.parameters.begin(), u.parameters.end(),
            [](const ParameterDistribution& a, const ParameterDistribution& b) { return a.key < b.key; });
  check_dead_bands(u, nominal, source_name);
  return u;
}

Uncertainty load_uncertainty(const std::string& path, const VehicleParams& nominal) {
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  return parse_uncertainty(text, path, nominal);
}

Uncertainty default_uncertainty(const VehicleParams& nominal) {
  return parse_uncertainty(default_config_text(), "<built-in microrov.toml>", nominal);
}

EnsembleDesign design(const Uncertainty& u, std::size_t size, std::uint64_t seed) {
  if (size == 0) throw std::invalid_argument("ensemble: the size must be at least 1");
  EnsembleDesign d;
  d.seed = seed;
  d.size = size;
  d.dimension = u.parameters.size();
  d.sampling = u.sampling;
  d.unit.resize(size * d.dimension);
  std::vector<std::size_t> strata(size);
  for (std::size_t j = 0; j < d.dimension; ++j) {
    if (u.sampling == Sampling::monte_carlo) {
      for (std::size_t i = 0; i < size; ++i) d.unit[i * d.dimension + j] = unit(seed, i, j);
      continue;
    }
    // Latin hypercube: a seeded Fisher-Yates permutation of the strata per parameter, and a
    // uniform position inside each stratum.
    for (std::size_t i = 0; i < size; ++i) strata[i] = i;
    const std::uint64_t stream = splitmix64(seed ^ 0x4c48530000000000ull) + j;
    for (std::size_t k = size - 1; k > 0; --k) std::swap(strata[k], strata[bounded(splitmix64(splitmix64(stream) + k), k + 1)]);
    for (std::size_t i = 0; i < size; ++i)
      d.unit[i * d.dimension + j] = (static_cast<double>(strata[i]) + unit(seed, i, j)) / static_cast<double>(size);
  }
  return d;
}

VehicleSample sample(const VehicleParams& nominal, const Uncertainty& u, const EnsembleDesign& d, std::size_t index) {
  if (index >= d.size) throw std::invalid_argument("ensemble: sample " + std::to_string(index) + " of " + std::to_string(d.size));
  if (d.dimension != u.parameters.size()) throw std::invalid_argument("ensemble: the design has another dimension than the uncertainty");
  VehicleSample s;
  s.index = index;
  s.sensor_seed = splitmix64(splitmix64(d.seed + 0x632be59bd9b4e019ull) + index);
  s.params = nominal;
  s.values.resize(d.dimension);
  const double* row = d.row(index);
  for (std::size_t j = 0; j < d.dimension; ++j) {
    s.values[j] = u.parameters[j].quantile(row[j]);
    s.params = with_parameter(std::move(s.params), u.parameters[j].key, s.values[j]);
  }
  validate(s.params, u.source + " (sample " + std::to_string(index) + ")");
  return s;
}

double parameter(const VehicleParams& p, const std::string& key) {
  const auto it = fields().find(key);
  if (it == fields().end() || !it->second.number) throw std::invalid_argument("no numeric vehicle parameter '" + key + "'");
  VehicleParams copy = p;
  return it->second.number(copy);
}

VehicleParams with_parameter(VehicleParams p, const std::string& key, double value) {
  const auto it = fields().find(key);
  if (it == fields().end() || !it->second.number) throw std::invalid_argument("no numeric vehicle parameter '" + key + "'");
  it->second.number(p) = value;
  return p;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    if (p == 0.0) return -HUGE_VAL;
    if (p == 1.0) return HUGE_VAL;
    return std::nan("");
  }
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  double x;
  if (p < p_low || p > 1.0 - p_low) {
    const double q = std::sqrt(-2.0 * std::log(p < p_low ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - p_low) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  // One Halley step on the exact CDF (erfc keeps the tails accurate).
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * M_PI) * std::exp(x * x / 2.0);
  return x - u / (1.0 + x * u / 2.0);
}

}  // namespace microrov::vehicle
