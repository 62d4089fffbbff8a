#include "microrov/vehicle/scenario_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "microrov/lti/transfer_function.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::vehicle {
namespace {

TEST(ScenarioMetrics, RmsPeakEffortAndSaturationOfAKnownRecord) {
  VehicleParams p = default_params();
  p.vertical.max_command_units = 100.0;
  p.rear.max_command_units = 50.0;
  Record r(telemetry_columns());
  auto row = [&](double t, double z, double zsp, double yaw, double uh, double uy) {
    std::vector<double> v(telemetry_columns().size(), 0.0);
    auto set = [&](const char* name, double x) {
      for (std::size_t i = 0; i < v.size(); ++i)
        if (telemetry_columns()[i] == name) v[i] = x;
    };
    set("t", t);
    set("depth_true_m", z);
    set("depth_sp_m", zsp);
    set("yaw_true_rad", yaw);
    set("yaw_sp_rad", 0.0);
    set("u_heave", uh);
    set("u_yaw", uy);
    r.add_row(v);
  };
  row(0.0, 1.0, 1.0, 0.0, 10.0, 0.0);
  row(0.5, 1.3, 1.0, -0.4, 100.0, 50.0);   // both at their limits
  row(1.0, 0.6, 1.0, 0.3, 10.0, -50.0);    // rear only
  row(1.5, 1.0, 1.0, 0.0, -100.0, 0.0);    // vertical only
  const ScenarioMetrics m = scenario_metrics(r, p);
  EXPECT_DOUBLE_EQ(m.duration_s, 1.5);
  EXPECT_NEAR(m.depth_m.rms, std::sqrt((0.09 + 0.16) / 4.0), 1e-12);
  EXPECT_NEAR(m.depth_m.peak, 0.4, 1e-12);
  EXPECT_NEAR(m.yaw_rad.rms, std::sqrt((0.16 + 0.09) / 4.0), 1e-12);
  EXPECT_NEAR(m.yaw_rad.peak, 0.4, 1e-12);
  EXPECT_NEAR(m.u_heave.rms, std::sqrt((90.0 * 90.0 + 110.0 * 110.0) / 4.0), 1e-9);
  EXPECT_DOUBLE_EQ(m.u_heave.peak, 100.0);
  EXPECT_DOUBLE_EQ(m.u_yaw.peak, 50.0);
  EXPECT_DOUBLE_EQ(m.saturated_vertical_s, 1.0);
  EXPECT_DOUBLE_EQ(m.saturated_rear_s, 1.0);
  EXPECT_DOUBLE_EQ(m.saturated_s, 1.5);
  EXPECT_THROW(scenario_metrics(Record(telemetry_columns()), p), std::invalid_argument);
}

// The heave->yaw feed-forward with the static ratio of the paper's coupling and yaw models
// (eq 17 over eq 29 at s = 0) removes about a third of the yaw the heave steps cause (measured:
// peak 0.117 -> 0.074 rad, RMS 0.024 -> 0.016 rad); the rest comes from the dynamics a static
// gain cannot cancel (thruster lag, the rotor's spin-up reaction).
TEST(ScenarioMetrics, FeedForwardReducesTheYawDeviationOfScenarioI) {
  const VehicleParams& p = default_params();
  const double ff = -lti::dcgain(paper_coupled_tf()) / lti::dcgain(paper_yaw());
  EXPECT_NEAR(ff, -0.0953, 5e-4);
  Simulator a(p, 5), b(p, 5);
  ClosedLoopOptions o = default_scenario(1);
  const ScenarioMetrics off = scenario_metrics(run_closed_loop(a, p, o), p);
  o.heave_to_yaw_ff = ff;
  const Record rec = run_closed_loop(b, p, o);
  const ScenarioMetrics on = scenario_metrics(rec, p);
  EXPECT_DOUBLE_EQ(rec.metadata()["heave_to_yaw_ff"].get<double>(), ff);
  EXPECT_LT(on.yaw_rad.peak, 0.7 * off.yaw_rad.peak) << off.yaw_rad.peak << " -> " << on.yaw_rad.peak;
  EXPECT_LT(on.yaw_rad.rms, 0.75 * off.yaw_rad.rms) << off.yaw_rad.rms << " -> " << on.yaw_rad.rms;
  // Depth tracking is unaffected by what the feed-forward does to the rear thrusters.
  EXPECT_NEAR(on.depth_m.rms, off.depth_m.rms, 0.05 * off.depth_m.rms);
}

}  // namespace
}  // namespace microrov::vehicle
