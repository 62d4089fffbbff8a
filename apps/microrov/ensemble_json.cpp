#include "ensemble_json.hpp"

#include "cli_support.hpp"

namespace microrov::cli {

using nlohmann::json;

namespace {

json step_json(const ensemble::StepMetrics& m) {
  return {{"peak_time_s", number(m.peak_time_s)}, {"overshoot_pct", number(m.overshoot_pct)}, {"settling_time_s", number(m.settling_time_s)}};
}

}  // namespace

json outcome_json(const ensemble::SampleOutcome& o) {
  return {{"index", o.index},
          {"sensor_seed", o.sensor_seed},
          {"failure", o.completed() ? json(nullptr) : json(ensemble::to_string(o.failure))},
          {"heave", step_json(o.heave)},
          {"yaw", step_json(o.yaw)},
          {"scenario1", {{"yaw_peak_rad", number(o.scenario1_yaw_peak_rad)}, {"yaw_rms_rad", number(o.scenario1_yaw_rms_rad)},
                         {"saturated_s", number(o.scenario1_saturated_s)}}},
          {"scenario2", {{"depth_peak_m", number(o.scenario2_depth_peak_m)}, {"depth_rms_m", number(o.scenario2_depth_rms_m)},
                         {"saturated_s", number(o.scenario2_saturated_s)}}},
          {"pass", {{"heave", {{"peak_time", o.heave_pass.peak_time}, {"overshoot", o.heave_pass.overshoot},
                                {"settling_time", o.heave_pass.settling_time}}},
                    {"yaw", {{"peak_time", o.yaw_pass.peak_time}, {"overshoot", o.yaw_pass.overshoot},
                              {"settling_time", o.yaw_pass.settling_time}}},
                    {"all", o.all()}}},
          {"score", number(o.score)}};
}

json parameters_json(const vehicle::Uncertainty& u) {
  json params = json::array();
  for (const auto& p : u.parameters)
    params.push_back({{"key", p.key},
                      {"distribution", p.kind == vehicle::ParameterDistribution::Kind::uniform ? "uniform" : "normal"},
                      {"nominal", p.nominal},
                      {"lo", p.lo},
                      {"hi", p.hi},
                      {"sigma", p.sigma}});
  return params;
}

json pass_rates_json(const ensemble::Summary& s) {
  json pass = json::array();
  for (const ensemble::PassRate& p : s.pass)
    pass.push_back({{"spec", p.spec}, {"passed", p.passed}, {"total", p.total}, {"rate", p.rate}, {"interval", {p.interval.lo, p.interval.hi}}});
  return pass;
}

json metrics_json(const ensemble::Summary& s) {
  json metrics = json::array();
  for (const ensemble::MetricSummary& m : s.metrics)
    metrics.push_back({{"metric", m.metric}, {"p5", number(m.p5)}, {"p50", number(m.p50)}, {"p95", number(m.p95)}, {"worst", number(m.worst)}});
  return metrics;
}

json drivers_json(const ensemble::Summary& s) {
  json drivers = json::array();
  for (const ensemble::Driver& d : s.drivers)
    drivers.push_back({{"parameter", d.parameter}, {"rho_score", d.rho_score}, {"rho_failure", d.rho_failure}});
  return drivers;
}

}  // namespace microrov::cli
