#include "microrov/ensemble/sample_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "microrov/lti/step_info.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/scenario_metrics.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::ensemble {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double step_start_s = 2.0;  // the loops hold the trim this long before the step

struct Diverged {};

vehicle::ClosedLoopOptions loop(int scenario, const Gains& g) {
  vehicle::ClosedLoopOptions o = vehicle::default_scenario(scenario);
  o.heave = g.heave;
  o.yaw = g.yaw;
  o.heave_to_yaw_ff = g.heave_to_yaw_ff;
  return o;
}

// The record's true outputs must stay finite and physical (a vehicle 1 km down has diverged).
void check_finite(const vehicle::Record& r) {
  for (const char* c : {"depth_true_m", "yaw_true_rad"})
    for (double v : r.column(c))
      if (!(std::abs(v) < 1e3)) throw Diverged{};
}

vehicle::Record run(const vehicle::VehicleParams& p, std::uint64_t seed, const vehicle::ClosedLoopOptions& o) {
  vehicle::Simulator sim(p, seed);
  vehicle::Record r = vehicle::run_closed_loop(sim, p, o);
  check_finite(r);
  return r;
}

// Tp, %OS and 2 % Ts of an output after the step (MATLAB's stepinfo on the samples).
StepMetrics step_metrics(const vehicle::Record& r, const char* column, double target) {
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& y = r.column(column);
  std::vector<double> ts, ys;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= step_start_s - 1e-9) {
      ts.push_back(t[k] - step_start_s);
      ys.push_back(y[k]);
    }
  const lti::StepInfo s = lti::step_info(ts, ys, target);
  // Still outside the band at the end: peak and overshoot stand, the settling time is not reached.
  if (s.status == lti::StepInfo::Status::not_settled) return {s.peak_time, s.overshoot, inf};
  if (!s.ok()) return {inf, inf, inf};
  StepMetrics m{s.peak_time, s.overshoot, s.settling_time};
  for (double* v : {&m.peak_time_s, &m.overshoot_pct, &m.settling_time_s})
    if (!std::isfinite(*v)) *v = inf;
  return m;
}

AxisPass judge(const StepMetrics& m, const control::AxisSpecs& s) {
  return {m.peak_time_s <= s.max_peak_time_s, m.overshoot_pct <= s.max_overshoot_pct, m.settling_time_s <= s.max_settling_time_s};
}

double ratio(double value, double limit) { return limit > 0.0 ? value / limit : (value > 0.0 ? inf : 0.0); }

double score(const StepMetrics& m, const control::AxisSpecs& s) {
  return std::max({ratio(m.peak_time_s, s.max_peak_time_s), ratio(m.overshoot_pct, s.max_overshoot_pct),
                   ratio(m.settling_time_s, s.max_settling_time_s)});
}

}  // namespace

const char* to_string(Failure f) {
  switch (f) {
    case Failure::none: return "none";
    case Failure::cannot_trim: return "cannot trim";
    case Failure::diverged: return "diverged";
    case Failure::error: return "error";
  }
  return "error";
}

vehicle::VehicleParams as_flown(const vehicle::VehicleParams& p, const Experiments& e) {
  vehicle::VehicleParams q = p;
  if (e.fast_step) q.internal_step_s = vehicle::fast_step(p);
  return q;
}

SampleOutcome run_sample(const vehicle::VehicleParams& given, std::uint64_t sensor_seed, const Gains& g, const Experiments& e) {
  SampleOutcome out;
  out.sensor_seed = sensor_seed;
  try {
    const vehicle::VehicleParams p = as_flown(given, e);
    vehicle::ClosedLoopOptions heave = loop(1, g);
    heave.depth = {{0.0, step_start_s}, {e.depth_m, e.depth_m + e.heave_step_m}};
    heave.yaw_sp = {{0.0}, {0.0}};
    heave.duration_s = step_start_s + e.step_horizon_s;
    out.heave = step_metrics(run(p, sensor_seed, heave), "depth_true_m", e.depth_m + e.heave_step_m);

    vehicle::ClosedLoopOptions yaw = loop(2, g);
    yaw.depth = {{0.0}, {e.depth_m}};
    yaw.yaw_sp = {{0.0, step_start_s}, {0.0, e.yaw_step_rad}};
    yaw.duration_s = step_start_s + e.step_horizon_s;
    // The yaw loop is judged on the heading it regulates, the gyro's integral: smooth, but drifting
    // from the truth with the gyro's bias, which no gain can correct (the IMU has no compass).
    out.yaw = step_metrics(run(p, sensor_seed, yaw), "yaw_rad", e.yaw_step_rad);

    const vehicle::Record r1 = run(p, sensor_seed, loop(1, g));
    const vehicle::ScenarioMetrics s1 = vehicle::scenario_metrics(r1, p);
    const vehicle::ScenarioMetrics s2 = vehicle::scenario_metrics(run(p, sensor_seed, loop(2, g)), p);
    // The heading the dives push off its setpoint, on the gyro's integral as the yaw step (a
    // drifting bias would otherwise dominate a 100 s scenario).
    const vehicle::Tracking heading = vehicle::tracking(r1.column("yaw_rad"), r1.column("yaw_sp_rad"));
    out.scenario1_yaw_peak_rad = heading.peak;
    out.scenario1_yaw_rms_rad = heading.rms;
    out.scenario1_saturated_s = s1.saturated_s;
    out.scenario2_depth_peak_m = s2.depth_m.peak;
    out.scenario2_depth_rms_m = s2.depth_m.rms;
    out.scenario2_saturated_s = s2.saturated_s;
  } catch (const Diverged&) {
    out.failure = Failure::diverged;
  } catch (const std::invalid_argument& ex) {
    // trim() refuses a depth or yaw the thrusters cannot hold; anything else is an error.
    out.failure = std::string(ex.what()).rfind("trim:", 0) == 0 ? Failure::cannot_trim : Failure::error;
  } catch (const std::exception&) {
    out.failure = Failure::error;
  }
  if (!out.completed()) {
    out.heave = out.yaw = {inf, inf, inf};
    out.scenario1_yaw_peak_rad = out.scenario1_yaw_rms_rad = out.scenario2_depth_peak_m = out.scenario2_depth_rms_m = inf;
    out.scenario1_saturated_s = out.scenario2_saturated_s = inf;
    out.score = inf;
    return out;
  }
  out.heave_pass = judge(out.heave, e.heave);
  out.yaw_pass = judge(out.yaw, e.yaw);
  out.score = std::max(score(out.heave, e.heave), score(out.yaw, e.yaw));
  return out;
}

std::vector<double> SampleOutcome::to_numbers() const {
  return {static_cast<double>(index),
          static_cast<double>(failure),
          heave.peak_time_s,
          heave.overshoot_pct,
          heave.settling_time_s,
          yaw.peak_time_s,
          yaw.overshoot_pct,
          yaw.settling_time_s,
          scenario1_yaw_peak_rad,
          scenario1_yaw_rms_rad,
          scenario2_depth_peak_m,
          scenario2_depth_rms_m,
          scenario1_saturated_s,
          scenario2_saturated_s,
          score,
          static_cast<double>(sensor_seed >> 32),
          static_cast<double>(sensor_seed & 0xffffffffu),
          heave_pass.peak_time ? 1.0 : 0.0,
          heave_pass.overshoot ? 1.0 : 0.0,
          heave_pass.settling_time ? 1.0 : 0.0,
          yaw_pass.peak_time ? 1.0 : 0.0,
          yaw_pass.overshoot ? 1.0 : 0.0,
          yaw_pass.settling_time ? 1.0 : 0.0};
}

SampleOutcome SampleOutcome::from_numbers(const double* v) {
  SampleOutcome o;
  o.index = static_cast<std::size_t>(v[0]);
  o.failure = static_cast<Failure>(static_cast<int>(v[1]));
  o.heave = {v[2], v[3], v[4]};
  o.yaw = {v[5], v[6], v[7]};
  o.scenario1_yaw_peak_rad = v[8];
  o.scenario1_yaw_rms_rad = v[9];
  o.scenario2_depth_peak_m = v[10];
  o.scenario2_depth_rms_m = v[11];
  o.scenario1_saturated_s = v[12];
  o.scenario2_saturated_s = v[13];
  o.score = v[14];
  o.sensor_seed = (static_cast<std::uint64_t>(v[15]) << 32) | static_cast<std::uint64_t>(v[16]);
  o.heave_pass = {v[17] != 0.0, v[18] != 0.0, v[19] != 0.0};
  o.yaw_pass = {v[20] != 0.0, v[21] != 0.0, v[22] != 0.0};
  return o;
}

}  // namespace microrov::ensemble
