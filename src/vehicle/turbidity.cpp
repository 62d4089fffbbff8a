#include "microrov/vehicle/turbidity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace microrov::vehicle {

TurbidityField::TurbidityField(const TurbidityFieldParams& p, std::uint64_t seed) : p_(p), seed_(seed) {
  if (!(p.surface_ntu >= 0.0)) throw std::invalid_argument("turbidity field: surface_ntu must be >= 0");
  double last_depth = -1e300;
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    const TurbidityLayer& l = p.layers[i];
    const std::string at = "turbidity field: layer " + std::to_string(i + 1);
    if (!(l.thickness_m > 0.0)) throw std::invalid_argument(at + ": thickness_m must be > 0");
    if (!(l.ntu_below >= 0.0)) throw std::invalid_argument(at + ": ntu_below must be >= 0");
    if (!(l.depth_m > last_depth)) throw std::invalid_argument(at + ": layers must go deeper one after another");
    last_depth = l.depth_m;
  }
  if (p.plume_count < 0) throw std::invalid_argument("turbidity field: plume_count must be >= 0");
  if (!(p.plume_radius_min_m > 0.0 && p.plume_radius_max_m >= p.plume_radius_min_m))
    throw std::invalid_argument("turbidity field: plume radius range must be positive and ordered");
  if (!(p.plume_peak_min_ntu >= 0.0 && p.plume_peak_max_ntu >= p.plume_peak_min_ntu))
    throw std::invalid_argument("turbidity field: plume peak range must be non-negative and ordered");
  if (!(p.box_x_m > 0.0 && p.box_y_m > 0.0 && p.box_depth_m > 0.0))
    throw std::invalid_argument("turbidity field: the plume box must have positive sides");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < p.plume_count; ++k) {
    TurbidityPlume pl;
    pl.x_m = (u(rng) - 0.5) * p.box_x_m;
    pl.y_m = (u(rng) - 0.5) * p.box_y_m;
    pl.z_m = u(rng) * p.box_depth_m;
    pl.radius_m = p.plume_radius_min_m + u(rng) * (p.plume_radius_max_m - p.plume_radius_min_m);
    pl.peak_ntu = p.plume_peak_min_ntu + u(rng) * (p.plume_peak_max_ntu - p.plume_peak_min_ntu);
    plumes_.push_back(pl);
  }
}

double TurbidityField::layered_ntu(double z_m) const {
  double v = p_.surface_ntu, above = p_.surface_ntu;
  for (const TurbidityLayer& l : p_.layers) {
    v += 0.5 * (l.ntu_below - above) * (1.0 + std::tanh((z_m - l.depth_m) / (0.5 * l.thickness_m)));
    above = l.ntu_below;
  }
  return v;
}

double TurbidityField::ntu(double x_m, double y_m, double z_m) const {
  double v = layered_ntu(z_m);
  for (const TurbidityPlume& pl : plumes_) {
    const double dx = x_m - pl.x_m, dy = y_m - pl.y_m, dz = z_m - pl.z_m;
    v += pl.peak_ntu * std::exp(-(dx * dx + dy * dy + dz * dz) / (2.0 * pl.radius_m * pl.radius_m));
  }
  return v;
}

void TurbiditySensor::settle(double ntu) { out_v_ = lagged_v_ = p_.offset_v + ntu / p_.ntu_per_volt; }

TurbiditySensor::TurbiditySensor(const TurbiditySensorParams& p, std::uint64_t seed, double initial_ntu)
    : p_(p), rng_(seed), lagged_v_(p.offset_v + initial_ntu / p.ntu_per_volt) {
  if (!(p.ntu_per_volt > 0.0)) throw std::invalid_argument("turbidity sensor: ntu_per_volt must be > 0");
  if (!(p.time_constant_s >= 0.0) || !(p.noise_v >= 0.0)) throw std::invalid_argument("turbidity sensor: time constant and noise must be >= 0");
  if (!(p.rail_high_v > p.rail_low_v) || !(p.adc_reference_v > 0.0)) throw std::invalid_argument("turbidity sensor: rails and ADC reference");
  out_v_ = lagged_v_;
}

int TurbiditySensor::sample(double true_ntu, double dt_s) {
  const double target = p_.offset_v + true_ntu / p_.ntu_per_volt;
  // Exact discretisation of the first-order lag for a target held over dt.
  const double a = p_.time_constant_s > 0.0 ? std::exp(-dt_s / p_.time_constant_s) : 0.0;
  // Water of no finite turbidity (a position that diverged) leaves the lag where it was and the
  // output at the low rail, a dead sensor's reading that the firmware flags.
  if (std::isfinite(target)) lagged_v_ = a * lagged_v_ + (1.0 - a) * target;
  const double v = lagged_v_ + p_.noise_v * noise_(rng_);
  out_v_ = std::isfinite(target) && !std::isnan(v) ? std::clamp(v, p_.rail_low_v, p_.rail_high_v) : p_.rail_low_v;
  return counts_of(out_v_);
}

int TurbiditySensor::counts_of(double volts) const {
  // Range-checked as a double: NaN and values beyond an int's range have no int.
  const double counts = std::round(volts / p_.adc_reference_v * 1023.0);
  if (!(counts > 0.0)) return 0;
  return counts < 1023.0 ? static_cast<int>(counts) : 1023;
}

double TurbiditySensor::ntu_of(int counts) const {
  return (static_cast<double>(counts) / 1023.0 * p_.adc_reference_v - p_.offset_v) * p_.ntu_per_volt;
}

}  // namespace microrov::vehicle
