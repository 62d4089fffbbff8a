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

namespace microrov::vehicle {
namespace {

// Half common-mode command on the rear pair: the documented 0.25 m/s cruise, from the drag
// balance 2 T = Xu u + (Xuu + k L) u^2 (tether drag off, so that it is one number), and the
// distance run is the integral of the speed.
TEST(Simulator, HalfCommonModeCruisesAtTheDragBalance) {
  VehicleParams p = ideal();
  p.tether_surge_drag_n_s2_per_m3 = 0.0;
  Simulator sim(p, 1);
  const Commands hold = sim.settle(1.0, 0.0);
  sim.set_commands({hold.vertical, hold.left + 150.0, hold.right + 150.0});
  double run = 0.0;
  for (int i = 0; i < 40000; ++i) {  // 40 s
    sim.step(p.internal_step_s);
    run += sim.state().u * p.internal_step_s;
  }
  const double t = static_thrust(p.rear, hold.left + 150.0) + static_thrust(p.rear, hold.right + 150.0);
  const double a = p.surge_quadratic_drag_n_s2_per_m2, b = p.surge_linear_drag_n_s_per_m;
  const double u_ss = (-b + std::sqrt(b * b + 4 * a * t)) / (2 * a);
  EXPECT_NEAR(sim.state().u, u_ss, 1e-6);
  EXPECT_NEAR(u_ss, 0.25, 0.01);
  // The heading moved a little (the common mode does not change the yaw balance, the vertical
  // thruster's reaction does), so the straight-line distance is at most the run.
  const double dist = std::hypot(sim.state().north, sim.state().east);
  EXPECT_LE(dist, run + 1e-9);
  EXPECT_GT(dist, 0.95 * run);
  const Truth tr = sim.truth();
  EXPECT_EQ(tr.north_m, sim.state().north);
  EXPECT_EQ(tr.surge_m_s, sim.state().u);
  // With the tether's drag the vehicle slows as it pays out.
  VehicleParams q = ideal();
  Simulator slow(q, 1);
  const Commands h2 = slow.settle(1.0, 0.0);
  slow.set_commands({h2.vertical, h2.left + 150.0, h2.right + 150.0});
  slow.advance(40.0);
  EXPECT_LT(slow.state().u, u_ss - 0.01);
}

}  // namespace
}  // namespace microrov::vehicle
