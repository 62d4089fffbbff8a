// The water's turbidity and the vehicle's analog turbidity sensor, for survey missions.
//
// Field (NTU, at x north, y east, z down, metres): horizontal layers, each a smooth step from
// the turbidity above it to the one below (tanh over its thickness: half-way at its depth, as a
// thermocline or a sediment-laden bottom layer), plus plumes, 3-D Gaussian blobs (an outfall, a
// stirred-up patch) whose centres, sizes and peaks come from a seeded generator within a box.
//   ntu(x, y, z) = surface_ntu + sum_layers (below - above)/2 (1 + tanh((z - depth)/(thickness/2)))
//                  + sum_plumes peak exp(-|p - c|^2 / (2 radius^2))
// where each layer's `above` is the value reached above it. The same seed gives the same field.
//
// Sensor: an analog output (volts = offset + NTU / ntu_per_volt) through a first-order lag, with
// white noise, read by a 10-bit ADC against its reference; the output clips at the rails, which
// is how a stuck or saturated sensor shows (the firmware flags readings at a rail).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace microrov::vehicle {

struct TurbidityLayer {
  double depth_m;      // where the step is half-way
  double thickness_m;  // over which it happens (> 0)
  double ntu_below;    // the turbidity under the layer
};

struct TurbidityPlume {
  double x_m, y_m, z_m;
  double radius_m;  // standard deviation of the Gaussian
  double peak_ntu;
};

struct TurbidityFieldParams {
  double surface_ntu = 4.0;
  // A clear surface layer, a turbid band under 1.2 m and a muddy bottom layer under 2.5 m.
  std::vector<TurbidityLayer> layers = {{1.2, 0.4, 15.0}, {2.5, 0.6, 35.0}};
  // Plumes drawn by the seed: this many, centred in the box, radius and peak in these ranges.
  int plume_count = 3;
  double box_x_m = 40.0, box_y_m = 40.0, box_depth_m = 3.0;  // x, y in [-box/2, box/2], z in [0, box]
  double plume_radius_min_m = 1.5, plume_radius_max_m = 5.0;
  double plume_peak_min_ntu = 10.0, plume_peak_max_ntu = 60.0;
};

class TurbidityField {
 public:
  // Throws std::invalid_argument for a layer of zero or negative thickness, layers out of
  // depth order, negative turbidities or an empty range.
  TurbidityField(const TurbidityFieldParams& p, std::uint64_t seed);
  double ntu(double x_m, double y_m, double z_m) const;
  // The layered part alone (no plumes): the profile a vertical cast far from any plume sees.
  double layered_ntu(double z_m) const;
  const std::vector<TurbidityPlume>& plumes() const { return plumes_; }
  std::uint64_t seed() const { return seed_; }

 private:
  TurbidityFieldParams p_;
  std::vector<TurbidityPlume> plumes_;
  std::uint64_t seed_;
};

struct TurbiditySensorParams {
  double offset_v = 0.1;         // output at 0 NTU
  double ntu_per_volt = 25.0;    // the calibration the firmware inverts (0..100 NTU in 0.1..4.1 V)
  double time_constant_s = 0.5;  // first-order lag of the optics and the filter
  double noise_v = 0.004;        // white noise on the output, volts RMS
  double rail_low_v = 0.0, rail_high_v = 5.0;
  double adc_reference_v = 5.0;  // 10-bit ADC: counts = round(volts / reference * 1023)
};

class TurbiditySensor {
 public:
  TurbiditySensor(const TurbiditySensorParams& p, std::uint64_t seed, double initial_ntu = 0.0);
  // Advances the lag by dt_s towards the true turbidity and returns the ADC counts (0..1023).
  int sample(double true_ntu, double dt_s);
  // The lag at rest in water of this turbidity (a sensor powered before the dive).
  void settle(double ntu);
  double volts() const { return out_v_; }  // the last output, noise and rails included
  // The ADC's reading of a voltage (rounded, within 0..1023).
  int counts_of(double volts) const;
  // The inverse the firmware applies: NTU from counts.
  double ntu_of(int counts) const;

 private:
  TurbiditySensorParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  double lagged_v_;
  double out_v_ = 0.0;
};

}  // namespace microrov::vehicle
