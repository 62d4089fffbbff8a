#include "microrov/vehicle/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "fit.hpp"
#include "microrov/lti/time_response.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/linear_plant.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::vehicle {
namespace {

double max_abs_after(const Record& r, const std::string& col, double t0, double t1, double offset = 0.0) {
  double m = 0.0;
  const auto& t = r.column("t");
  const auto& v = r.column(col);
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1) m = std::max(m, std::abs(v[k] - offset));
  return m;
}

double value_at(const Record& r, const std::string& col, double t) {
  const auto& tt = r.column("t");
  const auto it = std::lower_bound(tt.begin(), tt.end(), t - 1e-9);
  return r.column(col)[static_cast<std::size_t>(it - tt.begin())];
}

TEST(ScenarioI, HeaveTracksStepsAndYawIsHeldAtZero) {
  const VehicleParams& p = default_params();
  Simulator sim(p, 11);
  const Record r = run_closed_loop(sim, p, default_scenario(1));
  EXPECT_NEAR(r.column("t").back(), 110.0, 1e-9);
  // Just before each new setpoint the depth has settled on the previous one (sensor noise aside).
  EXPECT_NEAR(value_at(r, "depth_true_m", 34.9), 1.0, 0.05);
  EXPECT_NEAR(value_at(r, "depth_true_m", 59.9), 1.5, 0.05);
  EXPECT_NEAR(value_at(r, "depth_true_m", 109.9), 0.5, 0.05);
  // The heave steps disturb the yaw (the coupling) but the yaw loop keeps it near 0.
  const double yaw_dev = max_abs_after(r, "yaw_true_rad", 0.0, 110.0);
  EXPECT_GT(yaw_dev, 1e-3);
  EXPECT_LT(yaw_dev, 0.3);
  // Commands stay inside the actuator limits.
  EXPECT_LE(max_abs_after(r, "u_heave", 0, 110), p.vertical.max_command_units);
  EXPECT_LE(max_abs_after(r, "u_yaw", 0, 110), p.rear.max_command_units);
}

TEST(ScenarioII, YawTracksStepsAndDepthIsHeld) {
  const VehicleParams& p = default_params();
  Simulator sim(p, 12);
  const Record r = run_closed_loop(sim, p, default_scenario(2));
  EXPECT_NEAR(value_at(r, "yaw_true_rad", 29.9), 0.5, 0.05);
  EXPECT_NEAR(value_at(r, "yaw_true_rad", 49.9), 1.0, 0.05);
  EXPECT_NEAR(value_at(r, "yaw_true_rad", 89.9), 0.0, 0.05);
  // Yaw does not drive heave: the depth stays at 1 m within the sensor-noise-driven wander.
  EXPECT_LT(max_abs_after(r, "depth_true_m", 0, 90, 1.0), 0.05);
}

TEST(Scenarios, RunOnThePapersTransferFunctionsToo) {
  VehicleParams p = default_params();
  p.depth_sensor.enabled = false;
  p.gyro.enabled = false;
  LinearPlant plant = LinearPlant::paper(1, p);
  const Record r = run_closed_loop(plant, p, default_scenario(1));
  EXPECT_NEAR(value_at(r, "depth_true_m", 34.9), 1.0, 0.02);
}

TEST(LinearPlant, EqualsLsimOfItsTransferFunction) {
  VehicleParams p = default_params();
  p.depth_sensor.enabled = false;
  p.gyro.enabled = false;
  LinearPlant plant = LinearPlant::paper(1, p);
  plant.settle(0.0, 0.0);
  std::vector<double> t, y;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(0.02 * k);
    plant.set_commands(mix(k < 500 ? 10.0 : -5.0, 0.0));
    y.push_back(plant.truth().depth_m);
    plant.advance(0.02);
  }
  std::vector<double> u(t.size());
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = k < 500 ? 10.0 : -5.0;
  const auto ref = lti::lsim(paper_heave(), u, t).y;
  for (std::size_t k = 0; k < y.size(); k += 50) EXPECT_NEAR(y[k], ref[k], 1e-9);
}

TEST(OpenLoop, RecordHasTheTelemetryColumnsAndMetadata) {
  const VehicleParams& p = default_params();
  Simulator sim(p, 3);
  OpenLoopOptions o;
  o.excitation.duration_s = 20.0;
  o.excitation.seed = 9;
  const Record r = run_open_loop(sim, p, o);
  EXPECT_EQ(r.columns(), telemetry_columns());
  EXPECT_EQ(r.rows(), 1001u);  // 50 Hz for 20 s
  EXPECT_TRUE(std::isnan(r.column("depth_sp_m")[0]));
  EXPECT_EQ(r.metadata()["excitation"]["seed"], 9);
  EXPECT_NEAR(r.column("t")[1], 0.02, 1e-12);
}

TEST(Record, WritesCsvAndSidecarAtomically) {
  Record r({"t", "a"});
  r.add_row({0.0, 1.5});
  r.add_row({0.02, std::nan("")});
  r.metadata()["seed"] = 4;
  const std::string path = ::testing::TempDir() + "record_test.csv";
  r.write(path);
  std::ifstream f(path);
  std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all, "t,a\n0,1.5\n0.02,\n");
  std::ifstream j(path + ".json");
  std::string meta((std::istreambuf_iterator<char>(j)), std::istreambuf_iterator<char>());
  EXPECT_NE(meta.find("\"seed\": 4"), std::string::npos);
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  EXPECT_THROW(r.write("/nonexistent-dir/x.csv"), std::runtime_error);
  EXPECT_THROW(r.add_row({1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace microrov::vehicle
