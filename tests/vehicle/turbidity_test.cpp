#include "microrov/vehicle/turbidity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace microrov::vehicle {
namespace {

TurbidityFieldParams layers_only() {
  TurbidityFieldParams p;
  p.plume_count = 0;
  return p;
}

TEST(TurbidityField, LayersStepHalfWayAtTheirDepths) {
  const TurbidityField f(layers_only(), 1);
  // The documented sum, term by term: 4 NTU, +11 over 1.2 m +- 0.2, +20 over 2.5 m +- 0.3.
  auto by_hand = [](double z) {
    return 4.0 + 5.5 * (1.0 + std::tanh((z - 1.2) / 0.2)) + 10.0 * (1.0 + std::tanh((z - 2.5) / 0.3));
  };
  for (double z : {0.0, 0.7, 1.2, 1.8, 2.5, 3.1, 5.0}) EXPECT_NEAR(f.ntu(3, -2, z), by_hand(z), 1e-12) << z;
  EXPECT_NEAR(f.ntu(0, 0, 0.0), 4.0, 1e-3);               // clear at the surface
  EXPECT_NEAR(f.ntu(0, 0, 1.2), (4.0 + 15.0) / 2, 0.01);  // half-way through the first step
  EXPECT_NEAR(f.ntu(0, 0, 2.5), (15.0 + 35.0) / 2, 0.01);
  EXPECT_NEAR(f.ntu(0, 0, 5.0), 35.0, 1e-3);               // the bottom layer
  // Monotone through a layer, and the same wherever x, y are without plumes.
  for (double z = 0.0; z < 4.0; z += 0.05) {
    EXPECT_LE(f.layered_ntu(z), f.layered_ntu(z + 0.05));
    EXPECT_EQ(f.ntu(10.0, -7.0, z), f.layered_ntu(z));
  }
}

TEST(TurbidityField, PlumesAreSeededAndPeakAtTheirCentres) {
  const TurbidityFieldParams p;
  const TurbidityField a(p, 7), b(p, 7), c(p, 8);
  ASSERT_EQ(a.plumes().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.plumes()[i].x_m, b.plumes()[i].x_m);
    EXPECT_EQ(a.plumes()[i].peak_ntu, b.plumes()[i].peak_ntu);
    const TurbidityPlume& pl = a.plumes()[i];
    EXPECT_LE(std::abs(pl.x_m), p.box_x_m / 2);
    EXPECT_GE(pl.z_m, 0.0);
    EXPECT_LE(pl.z_m, p.box_depth_m);
    EXPECT_GE(pl.radius_m, p.plume_radius_min_m);
    EXPECT_LE(pl.peak_ntu, p.plume_peak_max_ntu);
  }
  EXPECT_NE(a.plumes()[0].x_m, c.plumes()[0].x_m);
  // One plume alone over the layers: its peak at the centre, e^-1/2 of it one radius away.
  TurbidityFieldParams one = p;
  one.plume_count = 1;
  const TurbidityField f(one, 3);
  const TurbidityPlume& pl = f.plumes()[0];
  EXPECT_NEAR(f.ntu(pl.x_m, pl.y_m, pl.z_m) - f.layered_ntu(pl.z_m), pl.peak_ntu, 1e-9);
  EXPECT_NEAR(f.ntu(pl.x_m + pl.radius_m, pl.y_m, pl.z_m) - f.layered_ntu(pl.z_m), pl.peak_ntu * std::exp(-0.5), 1e-9);
}

TEST(TurbidityField, BadParametersAreRefused) {
  TurbidityFieldParams p = layers_only();
  p.layers[0].thickness_m = 0.0;
  EXPECT_THROW(TurbidityField(p, 1), std::invalid_argument);
  p = layers_only();
  std::swap(p.layers[0], p.layers[1]);
  EXPECT_THROW(TurbidityField(p, 1), std::invalid_argument);
  p = layers_only();
  p.surface_ntu = std::nan("");
  EXPECT_THROW(TurbidityField(p, 1), std::invalid_argument);
  p = TurbidityFieldParams{};
  p.plume_radius_min_m = 0.0;
  EXPECT_THROW(TurbidityField(p, 1), std::invalid_argument);
}

TEST(TurbiditySensor, FirstOrderLagAndTheCalibrationInverse) {
  TurbiditySensorParams p;
  p.noise_v = 0.0;
  TurbiditySensor s(p, 1, 0.0);
  // A step from 0 to 50 NTU: 63.2 % after one time constant (exact discretisation).
  double t = 0.0;
  const double dt = 0.02;
  while (t < p.time_constant_s - 1e-9) {
    s.sample(50.0, dt);
    t += dt;
  }
  const double expected_v = p.offset_v + (1.0 - std::exp(-1.0)) * 50.0 / p.ntu_per_volt;
  EXPECT_NEAR(s.volts(), expected_v, 1e-9);
  for (int k = 0; k < 500; ++k) s.sample(50.0, dt);
  const int counts = s.sample(50.0, dt);
  EXPECT_EQ(counts, static_cast<int>(std::lround((p.offset_v + 2.0) / 5.0 * 1023.0)));  // 2.1 V
  EXPECT_NEAR(s.ntu_of(counts), 50.0, 0.5 * 5.0 / 1023.0 * p.ntu_per_volt + 1e-9);  // within half a count
}

TEST(TurbiditySensor, SettledItReadsTheWaterAtOnce) {
  TurbiditySensorParams p;
  p.noise_v = 0.0;
  TurbiditySensor s(p, 1, 0.0);
  s.settle(20.0);
  EXPECT_NEAR(s.volts(), p.offset_v + 20.0 / p.ntu_per_volt, 1e-12);
  EXPECT_NEAR(s.ntu_of(s.sample(20.0, 0.02)), 20.0, 0.5 * 5.0 / 1023.0 * p.ntu_per_volt + 1e-9);
}

TEST(TurbiditySensor, ValuesWithoutAnIntAreRailsNotUndefinedCounts) {
  TurbiditySensorParams p;
  p.noise_v = 0.0;
  TurbiditySensor s(p, 1, 10.0);
  EXPECT_EQ(s.counts_of(1e308), 1023);
  EXPECT_EQ(s.counts_of(-1e308), 0);
  EXPECT_EQ(s.counts_of(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(s.counts_of(std::numeric_limits<double>::infinity()), 1023);
  // Water of no finite turbidity reads as the low rail, and the lag is kept for when it returns.
  EXPECT_EQ(s.sample(std::numeric_limits<double>::quiet_NaN(), 0.02), 0);
  EXPECT_EQ(s.volts(), p.rail_low_v);
  EXPECT_EQ(s.sample(10.0, 0.02), s.counts_of(p.offset_v + 10.0 / p.ntu_per_volt));
}

TEST(TurbiditySensor, NoiseHasItsRmsAndTheOutputClipsAtTheRails) {
  TurbiditySensorParams p;
  p.time_constant_s = 0.0;
  p.adc_reference_v = 1.0;  // fine counts for the statistics
  TurbiditySensor s(p, 42, 10.0);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    s.sample(10.0, 0.02);
    sum += s.volts();
    sum2 += s.volts() * s.volts();
  }
  const double mean = sum / n, rms = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, p.offset_v + 10.0 / p.ntu_per_volt, 3 * p.noise_v / std::sqrt(n) + 1e-6);
  EXPECT_NEAR(rms, p.noise_v, 0.05 * p.noise_v);
  TurbiditySensorParams q;
  TurbiditySensor high(q, 1, 0.0), low(q, 1, 0.0);
  int c = 0;
  for (int k = 0; k < 200; ++k) c = high.sample(500.0, 0.1);  // 20 V wanted: the upper rail
  EXPECT_EQ(high.volts(), q.rail_high_v);
  EXPECT_EQ(c, 1023);
  for (int k = 0; k < 200; ++k) c = low.sample(-50.0, 0.1);
  EXPECT_EQ(low.volts(), q.rail_low_v);
  EXPECT_EQ(c, 0);
}

}  // namespace
}  // namespace microrov::vehicle
