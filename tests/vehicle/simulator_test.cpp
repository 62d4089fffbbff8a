#include "microrov/vehicle/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "microrov/vehicle/config.hpp"

namespace microrov::vehicle {
namespace {

VehicleParams ideal() {
  VehicleParams p = default_params();
  p.depth_sensor.enabled = false;
  p.gyro.enabled = false;
  return p;
}

// 20 s of a demanding manoeuvre: dive and spin from the surface.
State run(const VehicleParams& p, double h) {
  Simulator sim(p, 1);
  sim.settle(0.5, std::nullopt);
  Commands u = mix(p.vertical.max_command_units * 0.6, p.rear.max_command_units * 0.5);
  sim.set_commands(u);
  for (int i = 0; i < static_cast<int>(std::lround(20.0 / h)); ++i) sim.step(h);
  return sim.state();
}

TEST(Simulator, Rk4ConvergesAtFourthOrder) {
  const VehicleParams p = ideal();
  const State ref = run(p, 6.25e-4);
  double prev_err = 0.0;
  for (double h : {2e-2, 1e-2, 5e-3}) {
    const State x = run(p, h);
    const double err = std::abs(x.z - ref.z) + std::abs(x.psi - ref.psi) + std::abs(x.r - ref.r);
    if (prev_err > 0.0) {
      EXPECT_GT(prev_err / err, 8.0) << "h = " << h << ", error " << err;  // 16 for an exact 4th order
    }
    prev_err = err;
  }
  const State x = run(p, 1e-3);  // the default step is converged far below the sensor noise
  EXPECT_LT(std::abs(x.z - ref.z) + std::abs(x.psi - ref.psi), 1e-8);
}

TEST(Simulator, AdvanceCountsWholeSteps) {
  Simulator sim(ideal(), 1);
  sim.advance(0.5);
  EXPECT_NEAR(sim.time(), 0.5, 1e-12);
  EXPECT_THROW(sim.advance(0.0005), std::invalid_argument);
  EXPECT_THROW(sim.advance(-1.0), std::invalid_argument);
}

TEST(Simulator, SettledVehicleStaysPut) {
  Simulator sim(ideal(), 1);
  sim.settle(2.0, 0.2);
  sim.advance(30.0);
  EXPECT_NEAR(sim.truth().depth_m, 2.0, 1e-9);
  EXPECT_NEAR(sim.truth().yaw_rad, 0.2, 1e-9);
}

TEST(Sensors, NoiseIsSeededAndHasTheConfiguredSpread) {
  const VehicleParams p = default_params();
  auto record = [&](std::uint64_t seed) {
    Simulator sim(p, seed);
    sim.settle(1.0, 0.0);
    std::vector<double> d;
    for (int i = 0; i < 2000; ++i) {
      sim.advance(0.02);
      d.push_back(sim.measure().depth_m - sim.truth().depth_m);
    }
    return d;
  };
  const auto a = record(7), b = record(7), c = record(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double mean = 0.0, sq = 0.0;
  for (double e : a) mean += e / static_cast<double>(a.size());
  for (double e : a) sq += (e - mean) * (e - mean) / static_cast<double>(a.size());
  const double expected = std::sqrt(p.depth_sensor.noise_std_m * p.depth_sensor.noise_std_m +
                                    p.depth_sensor.quantization_m * p.depth_sensor.quantization_m / 12.0);
  EXPECT_NEAR(std::sqrt(sq), expected, 0.1 * expected);
  EXPECT_NEAR(mean, 0.0, 4 * expected / std::sqrt(2000.0));
}

TEST(Sensors, GyroHeadingDriftsWithItsBias) {
  VehicleParams p = default_params();
  p.gyro.noise_std_rad_s = 0.0;
  p.gyro.bias_walk_rad_s_per_sqrt_s = 0.0;
  p.gyro.bias_initial_rad_s = 0.001;
  Simulator sim(p, 3);
  sim.settle(1.0, 0.0);
  sim.advance(100.0);
  EXPECT_NEAR(sim.measure().yaw_rad - sim.truth().yaw_rad, 0.1, 1e-3);  // 1 mrad/s for 100 s
  EXPECT_NEAR(sim.measure().yaw_rate_rad_s, 0.001, 1e-12);
}

TEST(Sensors, DisabledSensorsReturnTheTruth) {
  Simulator sim(ideal(), 5);
  sim.settle(1.0, std::nullopt);
  sim.set_commands(mix(100.0, 50.0));
  sim.advance(3.0);
  const Measurement m = sim.measure();
  EXPECT_EQ(m.depth_m, sim.truth().depth_m);
  EXPECT_EQ(m.yaw_rad, sim.truth().yaw_rad);
}

}  // namespace
}  // namespace microrov::vehicle
