// The fast path (vehicle::fast_step) against the reference it replaces, the 1 ms RK4 integration:
// Scenario I and II judged by scenario_metrics and by the step responses, for the paper's gains
// and an aggressive pair that saturates the thrusters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include "microrov/lti/step_info.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/scenario_metrics.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::vehicle {
namespace {

struct GainSet {
  const char* name;
  PiGains heave, yaw;
};

// The aggressive pair saturates the thrusters for seconds on each step of both scenarios.
const GainSet gain_sets[] = {{"MPA", paper_heave_mpa, paper_yaw_mpa},
                             {"MPRL", paper_heave_mprl, paper_yaw_mprl},
                             {"aggressive", {1500.0, 400.0}, {900.0, 250.0}}};

VehicleParams with_step(VehicleParams p, double h) {
  p.internal_step_s = h;
  return p;
}

Record run(const VehicleParams& p, int scenario, const GainSet& g) {
  ClosedLoopOptions o = default_scenario(scenario);
  o.heave = g.heave;
  o.yaw = g.yaw;
  Simulator sim(p, 21);
  return run_closed_loop(sim, p, o);
}

// The step responses of the stepped axis (depth in Scenario I, yaw in II), one per setpoint step,
// each normalised to a unit step so that steps down have a peak and an overshoot too.
std::vector<lti::StepInfo> step_responses(const Record& r, int scenario) {
  const ClosedLoopOptions o = default_scenario(scenario);
  const SetpointSchedule& s = scenario == 1 ? o.depth : o.yaw_sp;
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& y = r.column(scenario == 1 ? "depth_true_m" : "yaw_true_rad");
  std::vector<lti::StepInfo> out;
  for (std::size_t i = 1; i < s.times_s.size(); ++i) {
    const double t0 = s.times_s[i], t1 = i + 1 < s.times_s.size() ? s.times_s[i + 1] : o.duration_s + 1.0;
    const double from = s.values[i - 1], to = s.values[i];
    std::vector<double> ts, ys;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < t0 - 1e-9 || t[k] >= t1 - 1e-9) continue;
      ts.push_back(t[k] - t0);
      ys.push_back((y[k] - from) / (to - from));
    }
    out.push_back(lti::step_info(ts, ys, 1.0));
  }
  return out;
}

double relative(double fast, double ref) { return fast == ref ? 0.0 : std::abs(fast - ref) / std::abs(ref); }

TEST(FastStep, IsTheLargestStepThatDividesTheControlPeriodAndResolvesTheThrusterLag) {
  VehicleParams p = default_params();
  EXPECT_DOUBLE_EQ(fastest_time_constant(p), p.vertical.time_constant_s);  // 0.05 s
  EXPECT_DOUBLE_EQ(fast_step(p), 0.02);  // one step per 50 Hz control period: 0.4 of the lag
  p.control_rate_hz = 100.0;
  EXPECT_DOUBLE_EQ(fast_step(p), 0.01);
  p.control_rate_hz = 10.0;  // 100 ms: four steps of 25 ms = half the lag, and the 50 Hz sensors want 20 ms
  EXPECT_DOUBLE_EQ(fast_step(p), 0.02);
  p.depth_sensor.rate_hz = p.gyro.rate_hz = 10.0;
  EXPECT_DOUBLE_EQ(fast_step(p), 0.025);
  p.rear.time_constant_s = 0.01;  // a faster thruster: 5 ms
  EXPECT_DOUBLE_EQ(fast_step(p), 0.005);
  p.rear.time_constant_s = 0.05;
  p.heave_linear_drag_n_s_per_m = 500.0;  // heave drag faster than the lag: m / d = 4 ms
  EXPECT_NEAR(fast_step(p), 0.1 / 50.0, 1e-15);
  for (double rate : {50.0, 100.0, 37.0, 8.0}) {
    VehicleParams q = default_params();
    q.control_rate_hz = rate;
    q.depth_sensor.rate_hz = q.gyro.rate_hz = std::min(rate, 50.0);
    q.internal_step_s = fast_step(q);
    EXPECT_NO_THROW(validate(q, "fast step")) << rate << " Hz";
    EXPECT_LE(q.internal_step_s, max_internal_step(q) * (1.0 + 1e-12));
  }
}

TEST(FastStep, ParametersCarryingItReplayBitForBitFromTheirToml) {
  // An ensemble sample is written out as a vehicle TOML and replayed by `simulate --config`.
  const VehicleParams p = with_step(default_params(), fast_step(default_params()));
  std::ostringstream toml;
  toml << std::setprecision(17) << "[simulation]\ninternal_step_s = " << p.internal_step_s << "\n";
  const VehicleParams replay = parse_config(toml.str(), "sample.toml");
  ASSERT_EQ(replay.internal_step_s, p.internal_step_s);
  const Record a = run(p, 1, gain_sets[0]), b = run(replay, 1, gain_sets[0]);
  for (const std::string& c : a.columns()) EXPECT_EQ(a.column(c), b.column(c)) << c;
}

// Both integrations of one scenario with one gain set.
struct Pair {
  VehicleParams ref_p, fast_p;
  Record ref, fast;
};

Pair run_both(const VehicleParams& p, int scenario, const GainSet& g) {
  const VehicleParams fast_p = with_step(p, fast_step(p));
  return {p, fast_p, run(p, scenario, g), run(fast_p, scenario, g)};
}

const char* scenario_name(int scenario) { return scenario == 1 ? "Scenario I" : "Scenario II"; }

// Sensors on, as an ensemble runs: their samples fall on the same 50 Hz instants at both steps,
// so both runs see the same noise.
TEST(FastStep, ScenarioMetricsMatchTheOneMillisecondIntegration) {
  ASSERT_DOUBLE_EQ(default_params().internal_step_s, 1e-3);
  const double period = 1.0 / default_params().control_rate_hz;
  double worst = 0.0;
  for (const GainSet& g : gain_sets) {
    for (int scenario : {1, 2}) {
      SCOPED_TRACE(std::string(g.name) + " gains, " + scenario_name(scenario));
      const Pair r = run_both(default_params(), scenario, g);
      const ScenarioMetrics mr = scenario_metrics(r.ref, r.ref_p), mf = scenario_metrics(r.fast, r.fast_p);
      const double tracking[][2] = {{mf.depth_m.rms, mr.depth_m.rms},
                                    {mf.depth_m.peak, mr.depth_m.peak},
                                    {mf.yaw_rad.rms, mr.yaw_rad.rms},
                                    {mf.yaw_rad.peak, mr.yaw_rad.peak}};
      for (const auto& [f, ref] : tracking) {
        EXPECT_LE(relative(f, ref), 0.01) << f << " against " << ref;
        worst = std::max(worst, relative(f, ref));
      }
      EXPECT_NEAR(mf.saturated_s, mr.saturated_s, period);
      EXPECT_NEAR(mf.saturated_vertical_s, mr.saturated_vertical_s, period);
      EXPECT_NEAR(mf.saturated_rear_s, mr.saturated_rear_s, period);
      if (std::string(g.name) == "aggressive") {
        EXPECT_GT(mr.saturated_s, 1.0);  // the pair does reach the limits
      }
    }
  }
  std::cout << "tracking: largest relative deviation from the 1 ms integration " << worst << "\n";
}

// Sensors ideal: with noise the yaw of the aggressive pair never stays inside a 2 % band, so a
// settling time is defined only for the noise-free response.
TEST(FastStep, StepResponsesMatchTheOneMillisecondIntegration) {
  VehicleParams p = default_params();
  p.depth_sensor.enabled = p.gyro.enabled = false;
  double worst = 0.0;
  for (const GainSet& g : gain_sets) {
    for (int scenario : {1, 2}) {
      SCOPED_TRACE(std::string(g.name) + " gains, " + scenario_name(scenario));
      const Pair r = run_both(p, scenario, g);
      const std::vector<lti::StepInfo> sr = step_responses(r.ref, scenario), sf = step_responses(r.fast, scenario);
      ASSERT_EQ(sr.size(), 4u);
      for (std::size_t i = 0; i < sr.size(); ++i) {
        SCOPED_TRACE("step " + std::to_string(i + 1));
        ASSERT_TRUE(sr[i].ok());
        ASSERT_TRUE(sf[i].ok());
        const double metrics[][2] = {{sf[i].peak_time, sr[i].peak_time},
                                     {sf[i].overshoot, sr[i].overshoot},
                                     {sf[i].settling_time, sr[i].settling_time}};
        for (const auto& [f, ref] : metrics) {
          EXPECT_LE(relative(f, ref), 0.01) << f << " against " << ref << " (peak time s, overshoot %, settling time s)";
          worst = std::max(worst, relative(f, ref));
        }
      }
    }
  }
  std::cout << "step responses: largest relative deviation from the 1 ms integration " << worst << "\n";
}

}  // namespace
}  // namespace microrov::vehicle
