#include "reproduce_pipeline.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "cli_support.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/sysid/continuous.hpp"
#include "microrov/sysid/order_selection.hpp"
#include "microrov/tune/evaluator.hpp"
#include "microrov/tune/robust_cost.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/coupled_loop.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::cli {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// The robust MPA's campaign: 8 vehicles x 1800 evaluations of the engineered cost (60 us each),
// about a second on two cores.
constexpr std::size_t robust_tuning_size = 8;
constexpr unsigned robust_agents = 30, robust_iterations = 30;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A 50 Hz record as identification data at the identification rate, trends removed as
// `microrov identify` does by default.
sysid::IdData id_data(const vehicle::Record& r, const std::string& input, const std::string& output, std::size_t decimate,
                      const std::string& name) {
  const std::vector<double>& t = r.column("t");
  sysid::IdData d({r.column(input)}, r.column(output), t[1] - t[0]);
  d.input_names = {input};
  d.output_name = output;
  d.source = name;
  return sysid::detrend(sysid::downsample(d, decimate), sysid::DetrendType::linear);
}

std::string structure_text(sysid::ModelType type, const std::vector<int>& orders) {
  std::string s = type == sysid::ModelType::tf ? "tf" : sysid::to_string(type);
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  s += " [";
  for (std::size_t i = 0; i < orders.size(); ++i) s += (i ? " " : "") + std::to_string(orders[i]);
  return s + "]";
}

IdentifiedModel identify(const std::string& key, const std::string& title, sysid::ModelType type, const std::vector<int>& orders,
                         const sysid::IdData& train, const sysid::IdData& valid) {
  IdentifiedModel m;
  m.key = key;
  m.title = title;
  m.structure = structure_text(type, orders);
  m.input = train.input_names.front();
  m.output = train.output_name;
  m.model = sysid::estimate(type, train, orders);
  const sysid::CompareResult ct = sysid::compare(m.model, train), cv = sysid::compare(m.model, valid);
  m.fit_train = ct.fit_pct;
  m.fit_valid = cv.fit_pct;
  m.resid = sysid::resid(m.model, train);
  m.t_train = train.time();
  m.y_train = train.y;
  m.yhat_train = ct.yhat;
  m.t_valid = valid.time();
  m.y_valid = valid.y;
  m.yhat_valid = cv.yhat;
  if (m.model.tf) {
    m.continuous = m.model.tf->tf();
  } else {
    try {
      const sysid::ContinuousModel c = sysid::to_continuous(*m.model.poly);
      if (c.iodelay_s > 0.0) throw std::domain_error("a dead time of " + fmt::format("{:g}", c.iodelay_s) +
                                                     " s, which the designs cannot represent");
      m.continuous = c.tf;
      if (c.states_added) m.notes.push_back("d2c added states for poles on the negative real axis");
    } catch (const std::domain_error& e) {
      m.has_continuous = false;
      m.notes.push_back(std::string("no continuous form: ") + e.what());
    }
  }
  return m;
}

// The ARMAX orders the residual tests accept, the smallest first (sysid's Criterion::residuals).
IdentifiedModel select_armax(const sysid::IdData& train, const sysid::IdData& valid) {
  const std::vector<sysid::OrderCandidate> cands = sysid::select_order(
      sysid::ModelType::armax, train, &valid, {{2, 4}, {1, 3}, {1, 3}, {1, 1}}, sysid::Criterion::residuals);
  if (cands.empty() || !cands.front().error.empty()) throw std::runtime_error("identification: no ARMAX candidate could be estimated");
  IdentifiedModel m = identify("coupling_armax", "heave -> yaw coupling, ARMAX (residual-validated orders)",
                               sysid::ModelType::armax, cands.front().orders, train, valid);
  m.notes.push_back(cands.front().resid_pass
                        ? "orders: the smallest of " + std::to_string(cands.size()) +
                              " candidates (na 2-4, nb 1-3, nc 1-3, nk 1) whose residuals pass both tests"
                        : std::string("no candidate passes both residual tests: the lowest AIC is shown"));
  return m;
}

tune::CampaignResult campaign(const lti::TransferFunction& plant, const std::string& axis, const std::string& algorithm,
                              const ReproduceSettings& s) {
  tune::StepExperiment e;
  e.horizon_s = s.horizon_s;
  e.dt = 0.01;  // as `microrov tune`
  e.cost = tune::Cost::itae;
  tune::CampaignSettings cs;
  cs.algorithm = algorithm;
  cs.agents = s.agents;
  cs.iterations = s.iterations;
  cs.runs = s.runs;
  cs.seed = s.seed;
  // Table 3's search spaces.
  cs.lo = axis == "heave" ? 20.0 : 50.0;
  cs.hi = axis == "heave" ? 400.0 : 300.0;
  return tune::run_campaign(tune::LinearEvaluator(plant, e), cs);
}

// The engineered design beside Table 3: MPA at the same budget, at most 2 runs (the cost steps
// control::Pi through the thruster's limit, a few times slower than the linear ITAE), in [1, 2000]
// so that the vehicle, not the box, chooses the gains.
constexpr double engineered_lo = 1.0, engineered_hi = 2000.0;

void engineered_campaign(AxisDesign& d, const ReproduceSettings& s) {
  tune::StepExperiment e;
  e.horizon_s = s.horizon_s;
  e.dt = 0.01;
  e = tune::engineered_experiment(d.axis == "heave" ? vehicle::Axis::heave : vehicle::Axis::yaw, vehicle::default_params(), e);
  tune::CampaignSettings cs;
  cs.algorithm = "mpa";
  cs.agents = s.agents;
  cs.iterations = s.iterations;
  cs.runs = std::min(s.runs, 2u);  // one per core
  cs.seed = s.seed;
  cs.lo = engineered_lo;
  cs.hi = engineered_hi;
  const tune::LinearEvaluator ev(d.plant, e);
  d.engineered = tune::run_campaign(std::cref(ev), cs);
  d.engineered_terms = ev.engineered_terms(d.engineered->best.kp, d.engineered->best.ki);
}

LoopRow loop(const std::string& controller, const lti::TransferFunction& plant, double kp, double ki) {
  return {controller, kp, ki, lti::analyze_loop(plant, lti::pid(kp, ki))};
}

AxisDesign design(const std::string& axis, const lti::TransferFunction& plant, bool with_peers, bool paper,
                  const ReproduceSettings& s) {
  AxisDesign d;
  d.axis = axis;
  d.plant = plant;
  tune::MprlOptions mo;
  mo.specs = axis == "heave" ? control::heave_specs : control::yaw_specs;
  mo.kp_steps = mo.ki_steps = s.mprl_steps;
  mo.kp_hi = axis == "heave" ? 1000.0 : 600.0;  // as `microrov design`
  d.mprl = tune::mprl(plant, mo);
  d.campaigns.push_back(campaign(plant, axis, "mpa", s));
  if (with_peers)
    for (const std::string& name : tune::algorithm_names())
      if (name != "mpa") d.campaigns.push_back(campaign(plant, axis, name, s));
  engineered_campaign(d, s);
  d.loops.push_back(loop("MPRL", plant, d.mprl.choice.kp, d.mprl.choice.ki));
  d.loops.push_back(loop("MPA", plant, d.campaigns.front().best.kp, d.campaigns.front().best.ki));
  if (paper) {
    const vehicle::PiGains rl = axis == "heave" ? vehicle::paper_heave_mprl : vehicle::paper_yaw_mprl;
    const vehicle::PiGains mpa = axis == "heave" ? vehicle::paper_heave_mpa : vehicle::paper_yaw_mpa;
    d.loops.push_back(loop("paper MPRL", plant, rl.kp, rl.ki));
    d.loops.push_back(loop("paper MPA", plant, mpa.kp, mpa.ki));
  }
  return d;
}

ScenarioRun fly(const std::string& label, int scenario, vehicle::PiGains heave, vehicle::PiGains yaw, double ff,
                const ReproduceSettings& s) {
  const vehicle::VehicleParams& p = vehicle::default_params();
  vehicle::Simulator sim(p, s.seed);  // one sensor-noise seed for every run: differences are the controllers'
  vehicle::ClosedLoopOptions o = vehicle::default_scenario(scenario);
  o.heave = heave;
  o.yaw = yaw;
  o.heave_to_yaw_ff = ff;
  ScenarioRun r;
  r.label = label;
  r.scenario = scenario;
  r.heave_to_yaw_ff = ff;
  r.record = vehicle::run_closed_loop(sim, p, o);
  r.metrics = vehicle::scenario_metrics(r.record, p);
  return r;
}

AxisRobustness axis_robustness(const LoopRow& l) { return {l.analysis.margins, lti::diskmargin(l.analysis.open_loop)}; }

// The peak of each entry of a MIMO model.
std::vector<std::vector<lti::PeakGain>> entry_peaks(const lti::StateSpace& g) {
  std::vector<std::vector<lti::PeakGain>> out(static_cast<std::size_t>(g.outputs()));
  for (Eigen::Index i = 0; i < g.outputs(); ++i)
    for (Eigen::Index j = 0; j < g.inputs(); ++j)
      out[static_cast<std::size_t>(i)].push_back(
          lti::hinfnorm(lti::StateSpace(g.a, g.b.col(j), g.c.row(i), g.d.block(i, j, 1, 1), g.ts)));
  return out;
}

// The mode's controllers on its coupled models: MPRL, MPA, MPA with the feed-forward, and in paper
// mode the paper's own gains.
std::vector<RobustnessRow> robustness_rows(const ModeResults& m, const vehicle::CoupledModels& models, const std::string& coupling,
                                           double ff) {
  std::vector<RobustnessRow> rows;
  const lti::StateSpace plant = vehicle::coupled_plant(models);
  auto add = [&](const std::string& controller, const LoopRow& h, const LoopRow& y, double k) {
    RobustnessRow row;
    row.mode = m.mode;
    row.controller = controller;
    row.coupling = coupling;
    row.heave = {h.kp, h.ki};
    row.yaw = {y.kp, y.ki};
    row.heave_to_yaw_ff = k;
    row.heave_loop = axis_robustness(h);
    row.yaw_loop = axis_robustness(y);
    const lti::StateSpace controller_ss = vehicle::decentralised_pi(row.heave, row.yaw, k);
    row.coupled = lti::robustness(plant, controller_ss, 0.0);
    row.loop = lti::feedback_loop(plant, controller_ss);
    if (row.loop->stable) row.sensitivity_entries = entry_peaks(row.loop->output_sensitivity);
    rows.push_back(std::move(row));
  };
  add("MPRL", m.heave.loops[0], m.yaw.loops[0], 0.0);
  add("MPA", m.heave.loops[1], m.yaw.loops[1], 0.0);
  add("MPA + feed-forward", m.heave.loops[1], m.yaw.loops[1], ff);
  for (std::size_t i = 2; i < m.heave.loops.size() && i < m.yaw.loops.size(); ++i)
    add(m.heave.loops[i].controller, m.heave.loops[i], m.yaw.loops[i], 0.0);
  return rows;
}

}  // namespace

const IdentifiedModel* find_identified(const Results& r, const std::string& key) {
  for (const IdentifiedModel& m : r.identified)
    if (m.key == key) return &m;
  return nullptr;
}

std::string scenario_file(const ScenarioRun& run) {
  std::string f = "data/scenario" + std::to_string(run.scenario) + "_";
  for (char c : run.label)
    if (std::isalnum(static_cast<unsigned char>(c))) f += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (f.back() != '_') f += '_';
  return f + ".csv";
}

Results run_pipeline(const ReproduceSettings& s, const Progress& progress) {
  if (s.models != "both" && s.models != "paper" && s.models != "identified")
    throw InputError("--models: '" + s.models + "' is not one of both, paper, identified");
  Results r;
  r.settings = s;
  const bool identified = s.models != "paper", paper = s.models != "identified";
  const vehicle::VehicleParams& p = vehicle::default_params();
  auto t0 = Clock::now();

  if (identified) {
    progress("virtual pool: open-loop multistep experiments", 0.0);
    for (const auto& [axis_name, axis] : {std::pair{"heave", vehicle::Axis::heave}, std::pair{"yaw", vehicle::Axis::yaw}}) {
      for (const auto& [part, seed] : {std::pair{"train", s.seed}, std::pair{"valid", s.seed + 1}}) {
        vehicle::Simulator sim(p, seed);
        r.experiments.emplace(std::string(axis_name) + "_" + part, vehicle::run_open_loop(sim, p, vehicle::default_open_loop(axis, seed)));
      }
    }
    r.timings_s["virtual_pool"] = seconds_since(t0);

    t0 = Clock::now();
    progress("identification: transfer functions, ARMAX, residuals, cross-validation", 0.05);
    const auto& ht = r.experiments.at("heave_train");
    const auto& hv = r.experiments.at("heave_valid");
    const auto& yt = r.experiments.at("yaw_train");
    const auto& yv = r.experiments.at("yaw_valid");
    const sysid::IdData ct = id_data(ht, "u_heave", "yaw_rad", s.decimate, "heave_train.csv");
    const sysid::IdData cv = id_data(hv, "u_heave", "yaw_rad", s.decimate, "heave_valid.csv");
    r.identified.push_back(identify("coupling_tf", "heave -> yaw coupling, transfer function (eq 17)", sysid::ModelType::tf,
                                    {2, 1}, ct, cv));
    r.identified.push_back(select_armax(ct, cv));
    r.identified.push_back(identify("coupling_armax_paper", "heave -> yaw coupling, ARMAX of the paper's orders (eqs 25-28)",
                                    sysid::ModelType::armax, {3, 2, 2, 1}, ct, cv));
    r.identified.push_back(identify("heave", "heave: depth / vertical thrust (eq 30)", sysid::ModelType::tf, {2, 1},
                                    id_data(ht, "u_heave", "depth_m", s.decimate, "heave_train.csv"),
                                    id_data(hv, "u_heave", "depth_m", s.decimate, "heave_valid.csv")));
    r.identified.push_back(identify("yaw", "yaw: heading / differential thrust (eq 29)", sysid::ModelType::tf, {2, 1},
                                    id_data(yt, "u_yaw", "yaw_rad", s.decimate, "yaw_train.csv"),
                                    id_data(yv, "u_yaw", "yaw_rad", s.decimate, "yaw_valid.csv")));
    r.timings_s["identification"] = seconds_since(t0);
  }

  // Design and analysis: on the identified models (with the peers) and on the paper's.
  t0 = Clock::now();
  r.primary = identified ? "identified" : "paper";
  const double design_start = identified ? 0.1 : 0.0, design_share = 0.75;
  int done = 0;
  const int total = (identified ? 2 : 0) + (paper ? 2 : 0);
  auto step = [&](const std::string& what) {
    progress("design: " + what, design_start + design_share * done / std::max(1, total));
    ++done;
  };
  if (identified) {
    ModeResults m;
    m.mode = "identified";
    step("identified heave model, MPRL + MPA" + std::string(s.peers ? " + peers" : ""));
    m.heave = design("heave", find_identified(r, "heave")->continuous, s.peers, false, s);
    step("identified yaw model, MPRL + MPA" + std::string(s.peers ? " + peers" : ""));
    m.yaw = design("yaw", find_identified(r, "yaw")->continuous, s.peers, false, s);
    r.modes.push_back(std::move(m));
  }
  if (paper) {
    ModeResults m;
    m.mode = "paper";
    const bool peers = s.peers && !identified;
    step("paper's eq 30, MPRL + MPA");
    m.heave = design("heave", vehicle::paper_heave(), peers, true, s);
    step("paper's eq 29, MPRL + MPA");
    m.yaw = design("yaw", vehicle::paper_yaw(), peers, true, s);
    r.modes.push_back(std::move(m));
  }
  r.timings_s["design"] = seconds_since(t0);

  // Beyond the paper: cancel the vertical thruster's yaw torque with the ratio of the coupling
  // and yaw models' static gains (both are heading per thrust command through the same yaw dynamics).
  const IdentifiedModel* gc = find_identified(r, "coupling_tf");
  const IdentifiedModel* gy = find_identified(r, "yaw");
  if (gc && gy) {
    r.feed_forward = -lti::dcgain(gc->continuous) / lti::dcgain(gy->continuous);
    r.feed_forward_source = "identified coupling transfer function over identified yaw model, at s = 0";
  } else {
    r.feed_forward = -lti::dcgain(vehicle::paper_coupled_tf()) / lti::dcgain(vehicle::paper_yaw());
    r.feed_forward_source = "paper's eq 17 over eq 29, at s = 0";
  }
  if (!std::isfinite(r.feed_forward)) throw std::runtime_error("feed-forward: the models' static gains are not finite");

  // Robustness of the coupled heave-yaw loop: disk margins per loop, at the plant input and output,
  // multiloop, and the sensitivity peaks.
  t0 = Clock::now();
  progress("robustness: disk margins and sensitivities of the coupled loop", design_start + design_share);
  for (const ModeResults& m : r.modes) {
    if (m.mode == "paper") {
      for (RobustnessRow& row : robustness_rows(m, vehicle::paper_coupled_models(), "paper's eq 17", r.feed_forward))
        r.robustness.push_back(std::move(row));
    } else {
      const IdentifiedModel* h = find_identified(r, "heave");
      const IdentifiedModel* y = find_identified(r, "yaw");
      const IdentifiedModel* c = find_identified(r, "coupling_tf");
      if (!h->has_continuous || !y->has_continuous || !c->has_continuous) continue;
      for (RobustnessRow& row : robustness_rows(m, {h->continuous, y->continuous, c->continuous},
                                                "identified coupling " + c->structure, r.feed_forward))
        r.robustness.push_back(std::move(row));
    }
  }
  r.timings_s["robustness"] = seconds_since(t0);

  if (!s.verify) return r;

  // Verification on the nonlinear coupled vehicle with the primary mode's gains.
  t0 = Clock::now();
  progress("verification: Scenarios I and II on the nonlinear vehicle", 0.85);
  const ModeResults& pm = r.modes.front();
  const vehicle::PiGains h_mprl{pm.heave.loops[0].kp, pm.heave.loops[0].ki}, y_mprl{pm.yaw.loops[0].kp, pm.yaw.loops[0].ki};
  const vehicle::PiGains h_mpa{pm.heave.loops[1].kp, pm.heave.loops[1].ki}, y_mpa{pm.yaw.loops[1].kp, pm.yaw.loops[1].ki};
  for (int sc : {1, 2}) {
    r.scenarios.push_back(fly("MPRL", sc, h_mprl, y_mprl, 0.0, s));
    r.scenarios.push_back(fly("MPA", sc, h_mpa, y_mpa, 0.0, s));
  }
  r.scenarios.push_back(fly("MPA + feed-forward", 1, h_mpa, y_mpa, r.feed_forward, s));
  r.timings_s["verification"] = seconds_since(t0);

  if (s.ensemble == 0) return r;
  // Uncertain vehicles: the same gains on an ensemble of the built-in vehicle's uncertainty.
  t0 = Clock::now();
  progress("uncertain vehicles: the controllers on an ensemble of vehicles", 0.9);
  UncertainVehicles u;
  u.uncertainty = vehicle::default_uncertainty(vehicle::default_params());
  u.seed = s.seed;
  const vehicle::EnsembleDesign d = vehicle::design(u.uncertainty, s.ensemble, u.seed);
  for (std::size_t i = 0; i < s.ensemble; ++i) u.values.push_back(vehicle::sample(vehicle::default_params(), u.uncertainty, d, i).values);
  // Robust MPA: MPA minimising the CVaR of the engineered cost over the linearisations of other
  // vehicles of the same uncertainty (another seed, so that it is judged on vehicles it never saw),
  // in the engineered design's box.
  const tune::Aggregate how{tune::Aggregate::Kind::cvar, 0.9};
  const tune::Ensemble tuning = tune::make_ensemble(vehicle::default_params(), u.uncertainty, robust_tuning_size, s.seed + 1);
  auto robust_mpa = [&](vehicle::Axis axis) {
    tune::CampaignSettings cs;
    cs.agents = robust_agents;
    cs.iterations = robust_iterations;
    cs.runs = 1;
    cs.seed = s.seed;
    cs.parallelism = tune::Parallelism::batch;  // one run, its populations over the cores
    cs.lo = engineered_lo;
    cs.hi = engineered_hi;
    tune::StepExperiment e;
    e.horizon_s = s.horizon_s;
    e = tune::engineered_experiment(axis, vehicle::default_params(), e);
    const tune::RobustCost cost(tune::linear_plants(tuning.vehicles(), axis, e), how);
    const tune::CampaignResult c = tune::run_campaign(cost, cs);
    return vehicle::PiGains{c.best.kp, c.best.ki};
  };
  const vehicle::PiGains h_rob = robust_mpa(vehicle::Axis::heave), y_rob = robust_mpa(vehicle::Axis::yaw);
  u.robust_tuning = fmt::format(
      "Engineered MPA is section 3's engineered design (the ITAE through the thrusters' limits, with noise, effort and "
      "Section 5 penalties, on the nominal model). Robust MPA is MPA ({} agents, {} iterations, one run, bounds [{:g}, {:g}]) "
      "minimising the {} of that cost over the linearisations at 1 m of {} other vehicles of the same uncertainty (ensemble "
      "seed {}): heave kp {:.1f}, ki {:.1f}; yaw kp {:.1f}, ki {:.1f}.",
      robust_agents, robust_iterations, engineered_lo, engineered_hi, tune::to_string(how), robust_tuning_size, s.seed + 1, h_rob.kp, h_rob.ki,
      y_rob.kp, y_rob.ki);
  std::vector<std::pair<std::string, ensemble::Gains>> controllers{
      {"MPRL", {h_mprl, y_mprl, 0.0}}, {"MPA", {h_mpa, y_mpa, 0.0}}, {"MPA + feed-forward", {h_mpa, y_mpa, r.feed_forward}}};
  if (pm.heave.engineered && pm.yaw.engineered)
    controllers.push_back({"engineered MPA",
                           {{pm.heave.engineered->best.kp, pm.heave.engineered->best.ki}, {pm.yaw.engineered->best.kp, pm.yaw.engineered->best.ki}, 0.0}});
  controllers.push_back({"robust MPA", {h_rob, y_rob, 0.0}});
  for (const auto& [label, g] : controllers) {
    EnsembleRun run;
    run.label = label;
    run.gains = g;
    run.nominal = ensemble::run_sample(vehicle::default_params(), u.seed, g);
    run.outcomes = ensemble::run_samples(vehicle::default_params(), u.uncertainty, d, 0, s.ensemble, g);
    run.summary = ensemble::summarise(run.outcomes, u.uncertainty, u.values);
    u.runs.push_back(std::move(run));
  }
  r.uncertain = std::move(u);
  r.timings_s["uncertain_vehicles"] = seconds_since(t0);
  return r;
}

}  // namespace microrov::cli
