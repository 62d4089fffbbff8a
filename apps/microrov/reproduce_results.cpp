// results.json of `microrov reproduce`: every number of the run, in the CLI's JSON conventions.
#include <Eigen/Core>
#include <pagmo/config.hpp>

#include "cli_support.hpp"
#include "ensemble_json.hpp"
#include "microrov/control/specs.hpp"
#include "reproduce_pipeline.hpp"

namespace microrov::cli {

namespace {

using nlohmann::json;

json resid_json(const sysid::ResidResult& r) {
  return {{"acf_pass", r.acf_pass},           {"ccf_pass", r.ccf_pass},     {"acf_bound", r.acf_bound},
          {"ccf_bound", r.ccf_bound.front()}, {"acf_violations", r.acf_violations},
          {"ccf_violations", r.ccf_violations.front()}, {"samples", r.samples}, {"max_abs_acf", r.max_abs_acf}};
}

json identified_json(const IdentifiedModel& m) {
  return {{"title", m.title},
          {"structure", m.structure},
          {"orders", m.model.orders},
          {"input", m.input},
          {"output", m.output},
          {"parameters", m.model.parameter_count()},
          {"fit_pct", m.fit_train},
          {"validation", {{"fit_pct", m.fit_valid}}},
          {"resid", resid_json(m.resid)},
          // model.continuous is what `--model F.json` reads
          {"model", {{"type", sysid::to_string(m.model.type)},
                     {"continuous", m.has_continuous ? model_json(m.continuous) : json(nullptr)}}},
          {"notes", m.notes}};
}

json verdict_json(const control::AxisVerdict& v) {
  return {{"stable", v.stable},     {"peak_time", v.peak_time},     {"overshoot", v.overshoot},
          {"settling_time", v.settling_time}, {"infinite_gain_margin", v.gain_margin},
          {"phase_margin", v.phase_margin}, {"all", v.all()}};
}

json loop_json(const LoopRow& l, const control::AxisSpecs& specs) {
  const lti::LoopAnalysis& a = l.analysis;
  const bool ok = a.step.status == lti::StepInfo::Status::ok;
  const control::AxisVerdict v = control::check(
      {a.closed_loop_stable, ok ? a.step.peak_time : 1e300, ok ? a.step.overshoot : 1e300, ok ? a.step.settling_time : 1e300,
       a.margins.gain_margin_db, a.margins.phase_margin_deg},
      specs);
  return {{"controller", l.controller},
          {"kp", l.kp},
          {"ki", l.ki},
          {"closed_loop_stable", a.closed_loop_stable},
          {"closed_loop_poles", complex_list(a.closed_loop_poles)},
          {"step", ok ? json{{"peak_time", number(a.step.peak_time)},
                             {"settling_time", number(a.step.settling_time)},
                             {"overshoot_pct", number(a.step.overshoot)},
                             {"rise_time", number(a.step.rise_time)}}
                      : json(nullptr)},
          {"gain_margin_db", number(a.margins.gain_margin_db)},
          {"wcg", number(a.margins.wcg)},
          {"phase_margin_deg", number(a.margins.phase_margin_deg)},
          {"wcp", number(a.margins.wcp)},
          {"verdict", verdict_json(v)}};
}

json campaign_json(const tune::CampaignResult& c) {
  json runs = json::array();
  for (const tune::RunResult& r : c.runs)
    runs.push_back({{"seed", r.seed}, {"kp", r.kp}, {"ki", r.ki}, {"cost", r.cost}, {"evaluations", r.evaluations}});
  return {{"algorithm", c.settings.algorithm},
          {"agents", c.settings.agents},
          {"iterations", c.settings.iterations},
          {"runs", runs},
          {"bounds", {c.settings.lo, c.settings.hi}},
          {"seed", c.settings.seed},
          {"best", {{"kp", c.best.kp}, {"ki", c.best.ki}, {"cost", c.best.cost}, {"seed", c.best.seed}, {"on_bound", c.best_on_bound}}},
          {"stats", {{"mean", c.mean}, {"std", number(c.std)}, {"worst", c.worst}}}};
}

json specs_json(const control::AxisSpecs& s) {
  return {{"max_peak_time_s", s.max_peak_time_s},
          {"max_overshoot_pct", s.max_overshoot_pct},
          {"max_settling_time_s", s.max_settling_time_s},
          {"gain_margin", "inf"},
          {"min_phase_margin_deg_one_axis", control::min_phase_margin_deg}};
}

// The engineered design beside Table 3 (docs/tuning.md): its campaign, weights and terms.
json engineered_json(const AxisDesign& d) {
  if (!d.engineered) return nullptr;
  const tune::EngineeredTerms& t = d.engineered_terms;
  json j = campaign_json(*d.engineered);
  j["cost"] = "engineered";
  j["terms"] = {{"itae", t.itae},         {"noise", t.noise},           {"effort", t.effort},
                {"specs", t.specs},       {"tp_s", t.peak_time_s},      {"ts_s", t.settling_time_s},
                {"os_pct", t.overshoot_pct}, {"peak_command", t.peak_command}, {"saturated", t.saturated}};
  const tune::EngineeredCost w;
  j["weights"] = {{"noise", w.noise_weight}, {"effort", w.effort_weight}, {"specs", w.spec_weight}};
  return j;
}

json axis_json(const AxisDesign& d) {
  const control::AxisSpecs& specs = d.axis == "heave" ? control::heave_specs : control::yaw_specs;
  json loops = json::array();
  for (const LoopRow& l : d.loops) loops.push_back(loop_json(l, specs));
  json camps = json::array();
  for (const tune::CampaignResult& c : d.campaigns) camps.push_back(campaign_json(c));
  const tune::GridPoint& g = d.mprl.choice;
  return {{"plant", model_json(d.plant)},
          {"specs", specs_json(specs)},
          {"mprl",
           {{"grid", {{"kp", {d.mprl.kp_values.front(), d.mprl.kp_values.back(), d.mprl.kp_values.size()}},
                      {"ki", {d.mprl.ki_values.front(), d.mprl.ki_values.back(), d.mprl.ki_values.size()}}}},
            {"feasible", d.mprl.feasible},
            {"choice", {{"kp", g.kp}, {"ki", g.ki}, {"slack", g.slack}}}}},
          {"campaigns", camps},
          {"engineered", engineered_json(d)},
          {"loops", loops}};
}

json metrics_json(const vehicle::ScenarioMetrics& m) {
  return {{"duration_s", m.duration_s},
          {"depth_error_m", {{"rms", m.depth_m.rms}, {"peak", m.depth_m.peak}}},
          {"yaw_error_rad", {{"rms", m.yaw_rad.rms}, {"peak", m.yaw_rad.peak}}},
          {"u_heave", {{"rms", m.u_heave.rms}, {"peak", m.u_heave.peak}}},
          {"u_yaw", {{"rms", m.u_yaw.rms}, {"peak", m.u_yaw.peak}}},
          {"saturated_s", m.saturated_s},
          {"saturated_vertical_s", m.saturated_vertical_s},
          {"saturated_rear_s", m.saturated_rear_s}};
}

json disk_json(const lti::DiskMargin& m) {
  return {{"alpha", number(m.alpha)},
          {"skew", m.skew},
          {"gain_margin", {number(m.gain_margin_low), number(m.gain_margin_high)}},
          {"gain_margin_db", {number(m.gain_margin_low_db()), number(m.gain_margin_high_db())}},
          {"phase_margin_deg", number(m.phase_margin_deg)},
          {"frequency", number(m.frequency)}};
}

json peak_json(const lti::PeakGain& p) { return {{"value", number(p.value)}, {"frequency", number(p.frequency)}}; }

json multiloop_json(const lti::MultiloopMargin& m) {
  return {{"margin", disk_json(m.margin)},
          {"mu_upper", number(m.mu_upper)},
          {"mu_lower", number(m.mu_lower)},
          {"certified", m.certified}};
}

json robustness_row_json(const RobustnessRow& row) {
  auto axis = [](const AxisRobustness& a) {
    return json{{"classical", {{"gain_margin_db", number(a.classical.gain_margin_db)},
                               {"wcg", number(a.classical.wcg)},
                               {"phase_margin_deg", number(a.classical.phase_margin_deg)},
                               {"wcp", number(a.classical.wcp)}}},
                {"disk", disk_json(a.disk)}};
  };
  auto disks = [](const std::vector<lti::DiskMargin>& v) {
    json a = json::array();
    for (const lti::DiskMargin& m : v) a.push_back(disk_json(m));
    return a;
  };
  const lti::LoopRobustness& c = row.coupled;
  json entries = json::array();
  for (const auto& r : row.sensitivity_entries) {
    json e = json::array();
    for (const lti::PeakGain& p : r) e.push_back(peak_json(p));
    entries.push_back(e);
  }
  return {{"mode", row.mode},
          {"controller", row.controller},
          {"coupling", row.coupling},
          {"heave_pi", {{"kp", row.heave.kp}, {"ki", row.heave.ki}}},
          {"yaw_pi", {{"kp", row.yaw.kp}, {"ki", row.yaw.ki}}},
          {"heave_to_yaw_ff", row.heave_to_yaw_ff},
          {"heave_loop", axis(row.heave_loop)},
          {"yaw_loop", axis(row.yaw_loop)},
          {"coupled",
           {{"stable", c.stable},
            {"poles", complex_list(lti::Roots(c.poles.begin(), c.poles.end()))},
            {"input_loop_at_a_time", disks(c.input_loop_at_a_time)},
            {"output_loop_at_a_time", disks(c.output_loop_at_a_time)},
            {"input_multiloop", multiloop_json(c.input_multiloop)},
            {"output_multiloop", multiloop_json(c.output_multiloop)},
            {"sensitivity_peak", peak_json(c.sensitivity_peak)},
            {"complementary_peak", peak_json(c.complementary_peak)},
            {"control_peak", peak_json(c.control_peak)},
            {"output_sensitivity_entry_peaks", entries}}}};
}

}  // namespace

nlohmann::json results_json(const Results& r) {
  const ReproduceSettings& s = r.settings;
  json j;
  j["microrov"] = {{"version", "0.1.0"},
                   {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                 std::to_string(EIGEN_MINOR_VERSION)},
                   {"pagmo", std::to_string(PAGMO_VERSION_MAJOR) + "." + std::to_string(PAGMO_VERSION_MINOR) + "." +
                                 std::to_string(PAGMO_VERSION_PATCH)}};
  j["settings"] = {{"models", s.models},       {"seed", s.seed},
                   {"runs", s.runs},           {"agents", s.agents},
                   {"iterations", s.iterations}, {"budget_per_run", 2ull * s.agents * s.iterations},
                   {"peers", s.peers},         {"cost", "itae"},
                   {"horizon_s", s.horizon_s}, {"tuning_dt_s", 0.01},
                   {"identification_ts_s", 0.02 * static_cast<double>(s.decimate)},
                   {"decimate", s.decimate},   {"mprl_steps", s.mprl_steps},
                   {"settling_band_pct", 2.0}, {"resid_confidence_pct", 99.0}};
  json ex = json::object();
  for (const auto& [name, rec] : r.experiments)
    ex[name] = {{"file", "data/" + name + ".csv"}, {"rows", rec.rows()}, {"metadata", rec.metadata()}};
  j["virtual_pool"] = ex;
  json ids = json::object();
  for (const IdentifiedModel& m : r.identified) ids[m.key] = identified_json(m);
  j["identification"] = ids;
  json modes = json::object();
  for (const ModeResults& m : r.modes) {
    modes[m.mode] = {{"heave", axis_json(m.heave)}, {"yaw", axis_json(m.yaw)}};
    // The joint phase-margin rule of Section 5, for each controller pair.
    json rule = json::object();
    for (std::size_t i = 0; i < m.heave.loops.size() && i < m.yaw.loops.size(); ++i)
      rule[m.heave.loops[i].controller] = m.heave.loops[i].analysis.margins.phase_margin_deg >= control::min_phase_margin_deg ||
                                          m.yaw.loops[i].analysis.margins.phase_margin_deg >= control::min_phase_margin_deg;
    modes[m.mode]["phase_margin_rule"] = rule;
  }
  j["design"] = modes;
  json sc = json::array();
  for (const ScenarioRun& run : r.scenarios) {
    const json& md = run.record.metadata();
    sc.push_back({{"label", run.label},
                  {"scenario", run.scenario},
                  {"heave_pi", md["heave_pi"]},
                  {"yaw_pi", md["yaw_pi"]},
                  {"heave_to_yaw_ff", run.heave_to_yaw_ff},
                  {"file", scenario_file(run)},
                  {"metrics", metrics_json(run.metrics)}});
  }
  json rob = json::array();
  for (const RobustnessRow& row : r.robustness) rob.push_back(robustness_row_json(row));
  j["robustness"] = {{"skew", 0.0},
                     {"plant", "outputs [z, psi], inputs [u_heave, u_yaw]: [[heave, 0], [coupling, yaw]]"},
                     {"controller", "u = K (r - y), K = [[C_heave, 0], [ff C_heave, C_yaw]], C = kp + ki / s"},
                     {"rows", rob}};
  j["verification"] = {{"gains_from", r.primary}, {"sensor_seed", s.seed}, {"runs", sc}};
  // The feed-forward against the same controller without it.
  const ScenarioRun* base = nullptr;
  const ScenarioRun* ff = nullptr;
  for (const ScenarioRun& run : r.scenarios) {
    if (run.scenario == 1 && run.label == "MPA") base = &run;
    if (run.scenario == 1 && run.heave_to_yaw_ff != 0.0) ff = &run;
  }
  if (base && ff) {
    const double pk0 = base->metrics.yaw_rad.peak, pk1 = ff->metrics.yaw_rad.peak;
    const double rms0 = base->metrics.yaw_rad.rms, rms1 = ff->metrics.yaw_rad.rms;
    j["feed_forward"] = {{"gain", r.feed_forward},
                         {"source", r.feed_forward_source},
                         {"yaw_peak_rad", {{"without", pk0}, {"with", pk1}, {"reduction_pct", 100.0 * (1.0 - pk1 / pk0)}}},
                         {"yaw_rms_rad", {{"without", rms0}, {"with", rms1}, {"reduction_pct", 100.0 * (1.0 - rms1 / rms0)}}}};
  }
  if (r.uncertain) {
    const UncertainVehicles& u = *r.uncertain;
    json runs = json::array();
    for (const EnsembleRun& run : u.runs)
      runs.push_back({{"controller", run.label},
                      {"heave_pi", {{"kp", run.gains.heave.kp}, {"ki", run.gains.heave.ki}}},
                      {"yaw_pi", {{"kp", run.gains.yaw.kp}, {"ki", run.gains.yaw.ki}}},
                      {"ff", run.gains.heave_to_yaw_ff},
                      {"nominal", outcome_json(run.nominal)},
                      {"failed", run.summary.failed},
                      {"pass_rates", pass_rates_json(run.summary)},
                      {"metrics", metrics_json(run.summary)},
                      {"drivers", drivers_json(run.summary)}});
    j["uncertain_vehicles"] = {{"size", s.ensemble},
                               {"seed", u.seed},
                               {"sampling", vehicle::to_string(u.uncertainty.sampling)},
                               {"uncertainty", u.uncertainty.source},
                               {"parameters", parameters_json(u.uncertainty)},
                               {"robust_tuning", u.robust_tuning},
                               {"runs", runs}};
  }
  j["timings_s"] = r.timings_s;
  return j;
}

}  // namespace microrov::cli
