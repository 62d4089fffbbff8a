#include "microrov/ensemble/ensemble.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/scenario_metrics.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::ensemble {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The built-in distributions narrowed to a few parameters, so that an ensemble stays small.
vehicle::Uncertainty narrow(double mass_pct) {
  return vehicle::parse_uncertainty("[uncertainty.rigid_body]\nmass_kg = { uniform_pct = " + std::to_string(mass_pct) +
                                        " }\n[uncertainty.thrusters.vertical]\ngain_forward_n_per_unit = { uniform_pct = 20 }\n"
                                        "[uncertainty.tether]\ntwist_stiffness_n_m_per_rad = { uniform_pct = 40 }\n",
                                    "narrow.toml", vehicle::default_params());
}

TEST(Ensemble, SampleRunsArePlainSimulatorRuns) {
  const Gains g{{300.0, 60.0}, {200.0, 40.0}, 0.1};
  const SampleOutcome o = run_sample(vehicle::default_params(), 5, g);
  const vehicle::VehicleParams p = as_flown(vehicle::default_params(), {});
  EXPECT_EQ(p.internal_step_s, 0.02);  // one RK4 step per 50 Hz control period
  ASSERT_TRUE(o.completed());
  for (int scenario : {1, 2}) {
    vehicle::ClosedLoopOptions opt = vehicle::default_scenario(scenario);
    opt.heave = g.heave;
    opt.yaw = g.yaw;
    opt.heave_to_yaw_ff = g.heave_to_yaw_ff;
    vehicle::Simulator sim(p, 5);
    const vehicle::Record r = vehicle::run_closed_loop(sim, p, opt);
    const vehicle::ScenarioMetrics m = vehicle::scenario_metrics(r, p);
    if (scenario == 1) {
      double peak = 0.0;  // of the regulated heading (the gyro's integral) against its setpoint, 0
      for (double v : r.column("yaw_rad")) peak = std::max(peak, std::abs(v));
      EXPECT_TRUE(same_bits(o.scenario1_yaw_peak_rad, peak));
      EXPECT_GT(o.scenario1_yaw_rms_rad, 0.0);
      EXPECT_LT(o.scenario1_yaw_rms_rad, peak);
      EXPECT_TRUE(same_bits(o.scenario1_saturated_s, m.saturated_s));
    } else {
      EXPECT_TRUE(same_bits(o.scenario2_depth_peak_m, m.depth_m.peak));
      EXPECT_TRUE(same_bits(o.scenario2_depth_rms_m, m.depth_m.rms));
    }
  }
  // An ensemble without uncertain parameters is the nominal vehicle, sample after sample.
  const vehicle::VehicleParams& nominal = vehicle::default_params();
  const vehicle::Uncertainty none = vehicle::parse_uncertainty("", "none.toml", nominal);
  const vehicle::EnsembleDesign d = vehicle::design(none, 2, 9);
  const std::vector<SampleOutcome> runs = run_samples(nominal, none, d, 0, 2, g);
  const SampleOutcome direct = run_sample(nominal, vehicle::sample(nominal, none, d, 1).sensor_seed, g);
  EXPECT_EQ(runs[1].to_numbers().size(), SampleOutcome::numbers);
  for (std::size_t k = 1; k < SampleOutcome::numbers; ++k) EXPECT_TRUE(same_bits(runs[1].to_numbers()[k], direct.to_numbers()[k])) << k;
}

TEST(Ensemble, OutcomesTravelAsNumbers) {
  SampleOutcome o = run_sample(vehicle::default_params(), 3, Gains{});
  o.index = 41;
  o.sensor_seed = 0xfedcba9876543210ull;
  const std::vector<double> v = o.to_numbers();
  const SampleOutcome back = SampleOutcome::from_numbers(v.data());
  EXPECT_EQ(back.index, 41u);
  EXPECT_EQ(back.sensor_seed, o.sensor_seed);
  EXPECT_EQ(back.to_numbers(), v);
  EXPECT_EQ(back.all(), o.all());
}

TEST(Ensemble, SplitRangesAndThreadsGiveTheSameOutcomes) {
  const vehicle::VehicleParams& p = vehicle::default_params();
  const vehicle::Uncertainty u = narrow(10);
  const vehicle::EnsembleDesign d = vehicle::design(u, 6, 11);
  const std::vector<SampleOutcome> whole = run_samples(p, u, d, 0, 6, Gains{}, {}, 1);
  std::vector<SampleOutcome> parts = run_samples(p, u, d, 0, 2, Gains{}, {}, 2);
  const std::vector<SampleOutcome> rest = run_samples(p, u, d, 2, 6, Gains{}, {}, 2);
  parts.insert(parts.end(), rest.begin(), rest.end());
  ASSERT_EQ(parts.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(parts[i].to_numbers(), whole[i].to_numbers()) << i;
}

TEST(Ensemble, LaxSpecsPassEverySample) {
  const vehicle::VehicleParams& p = vehicle::default_params();
  const vehicle::Uncertainty u = narrow(10);
  const vehicle::EnsembleDesign d = vehicle::design(u, 8, 2);
  Experiments e;
  e.heave = {29.0, 1000.0, 29.0};
  e.yaw = {29.0, 1000.0, 29.0};
  const std::vector<SampleOutcome> o = run_samples(p, u, d, 0, 8, Gains{}, e);
  std::vector<std::vector<double>> values;
  for (std::size_t i = 0; i < 8; ++i) values.push_back(vehicle::sample(p, u, d, i).values);
  const Summary s = summarise(o, u, values);
  ASSERT_EQ(s.pass.back().spec, "all");
  EXPECT_EQ(s.pass.back().passed, 8u);
  EXPECT_DOUBLE_EQ(s.pass.back().rate, 1.0);
  EXPECT_NEAR(s.pass.back().interval.lo, 8.0 / (8.0 + 1.959963984540054 * 1.959963984540054), 1e-12);
  EXPECT_EQ(s.failed, 0u);
  EXPECT_EQ(s.worst.size(), 3u);
  EXPECT_EQ(s.drivers.size(), u.parameters.size());
  for (const MetricSummary& m : s.metrics) {
    EXPECT_LE(m.p5, m.p50) << m.metric;
    EXPECT_LE(m.p50, m.p95) << m.metric;
    EXPECT_LE(m.p95, m.worst) << m.metric;
  }
}

}  // namespace
}  // namespace microrov::ensemble

namespace microrov::ensemble {
namespace {

// A design that just meets a spec on the nominal vehicle is fragile: the vehicles whose thrusters
// are weaker (battery sag, wear: -25 % .. +5 %) settle later, and most of them miss it. With the
// spec twice as loose the same gains pass nearly everywhere.
TEST(Ensemble, AJustMetSpecIsFragile) {
  vehicle::VehicleParams p = vehicle::default_params();
  p.depth_sensor.enabled = false;  // ideal sensors: only the vehicle varies
  p.gyro.enabled = false;
  const vehicle::Uncertainty u = vehicle::parse_uncertainty(
      "[uncertainty.thrusters.vertical]\ngain_forward_n_per_unit = { uniform_pct = [-25, 5] }\n"
      "gain_reverse_n_per_unit = { uniform_pct = [-25, 5] }\n", "thrust.toml", p);
  const Gains g{{700.0, 250.0}, {270.0, 40.0}, 0.0};
  Experiments e;
  const SampleOutcome nominal = run_sample(p, 1, g, e);
  ASSERT_TRUE(nominal.completed());
  e.heave.max_settling_time_s = nominal.heave.settling_time_s * 1.01;
  e.heave.max_peak_time_s = e.heave.max_overshoot_pct = 1e3;
  const vehicle::EnsembleDesign d = vehicle::design(u, 12, 4);
  std::vector<std::vector<double>> values;
  for (std::size_t i = 0; i < 12; ++i) values.push_back(vehicle::sample(p, u, d, i).values);
  const std::vector<SampleOutcome> o = run_samples(p, u, d, 0, 12, g, e);
  const Summary tight = summarise(o, u, values);
  ASSERT_EQ(tight.pass[2].spec, "heave.settling_time");
  EXPECT_LT(tight.pass[2].rate, 0.4);
  // What drives it: the thrust gain (weaker -> slower -> a higher score).
  EXPECT_LT(tight.drivers.front().rho_score, -0.5);
  EXPECT_EQ(tight.drivers.front().parameter.rfind("thrusters.vertical.gain_", 0), 0u);

  e.heave.max_settling_time_s = nominal.heave.settling_time_s * 2.0;
  std::vector<SampleOutcome> loose = o;
  for (SampleOutcome& s : loose) s.heave_pass.settling_time = s.heave.settling_time_s <= e.heave.max_settling_time_s;
  EXPECT_GT(summarise(loose, u, values).pass[2].rate, 0.9);
}

}  // namespace
}  // namespace microrov::ensemble

namespace microrov::ensemble {
namespace {

// Vehicles too buoyant for the vertical thruster to hold at 1 m cannot be trimmed: each is a
// failed sample with its reason, the ensemble goes on, and nothing in the summary is NaN.
TEST(Ensemble, FailedSamplesAreCountedNotThrown) {
  const vehicle::VehicleParams& p = vehicle::default_params();
  const vehicle::Uncertainty u = vehicle::parse_uncertainty(
      "[uncertainty.heave]\nnet_buoyancy_n = { range = [-0.2, 8.0] }\n", "buoyant.toml", p);
  const vehicle::EnsembleDesign d = vehicle::design(u, 10, 1);
  std::vector<std::vector<double>> values;
  for (std::size_t i = 0; i < 10; ++i) values.push_back(vehicle::sample(p, u, d, i).values);
  const std::vector<SampleOutcome> o = run_samples(p, u, d, 0, 10, Gains{});
  std::size_t cannot_trim = 0;
  for (std::size_t i = 0; i < o.size(); ++i) {
    // The thruster holds about 2.8 N down at full command: above that the depth cannot be held.
    const bool too_buoyant = values[i][0] > 2.8;
    if (too_buoyant) {
      EXPECT_EQ(o[i].failure, Failure::cannot_trim) << values[i][0];
    }
    cannot_trim += o[i].failure == Failure::cannot_trim;
  }
  EXPECT_GE(cannot_trim, 6u);  // the strata above 2.8 N of [-0.2, 8]
  const Summary s = summarise(o, u, values);
  EXPECT_EQ(s.failed, cannot_trim);
  EXPECT_EQ(s.pass.back().passed, 0u);
  for (const MetricSummary& m : s.metrics) {
    EXPECT_FALSE(std::isnan(m.p5) || std::isnan(m.p50) || std::isnan(m.p95) || std::isnan(m.worst)) << m.metric;
    EXPECT_EQ(m.worst, std::numeric_limits<double>::infinity()) << m.metric;
  }
  EXPECT_GT(s.drivers.front().rho_score, 0.5);  // buoyancy drives the failures
  EXPECT_EQ(o[s.worst.front()].failure, Failure::cannot_trim);
}

}  // namespace
}  // namespace microrov::ensemble
