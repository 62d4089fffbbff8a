#include "tune.hpp"

#include <fmt/core.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/tune/campaign.hpp"
#include "microrov/tune/evaluator.hpp"
#include "microrov/tune/cluster_bfe.hpp"
#include "microrov/tune/robust_cost.hpp"
#include "microrov/scaleout/cluster.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/linearize.hpp"
#include "microrov/vehicle/uncertainty.hpp"
#include "model_option.hpp"

namespace microrov::cli {

namespace {

struct TuneArgs {
  std::string axis = "heave";
  bool axis_given = false, force_axis = false;
  ModelChoice model;
  std::string algorithm = "mpa";
  unsigned agents = 50, iterations = 50, runs = 10;
  std::string bounds;
  std::string cost = "engineered";
  double horizon = 30.0;
  double dt = 0.01;
  std::uint64_t seed = 1;
  std::string evaluator = "linear";
  std::string config;
  bool convergence = false;
  bool json = false;
  // Robust tuning: the cost aggregated over an ensemble of sampled vehicles.
  int robust = 0;
  bool robust_given = false;
  std::string aggregate = "mean";
  std::string uncertainty;
  std::uint64_t ensemble_seed = 1;
  bool aggregate_given = false, uncertainty_given = false, ensemble_seed_given = false;
};

// The ensemble a robust campaign tunes over, the cost on it, and the nominal vehicle's cost.
struct Robust {
  tune::Ensemble ensemble;
  tune::Aggregate how;
  std::string nominal_source;
  std::function<double(double, double)> nominal_cost;
  tune::RobustCost cost;
};

// The uncertainty of --robust: --uncertainty FILE, else the --config file's own [uncertainty]
// table when it has parameters, else the built-in MicroROV's.
vehicle::Uncertainty robust_uncertainty(const TuneArgs& a, const vehicle::VehicleParams& nominal) {
  if (!a.uncertainty.empty()) {
    vehicle::Uncertainty u;
    try {
      u = vehicle::load_uncertainty(a.uncertainty, nominal);
    } catch (const vehicle::ConfigError& e) {
      throw InputError(std::string("--uncertainty: ") + e.what());
    }
    if (u.parameters.empty()) throw InputError("--uncertainty: " + a.uncertainty + " has no [uncertainty] parameters");
    return u;
  }
  if (!a.config.empty()) {
    vehicle::Uncertainty u = vehicle::load_uncertainty(a.config, nominal);
    if (!u.parameters.empty()) return u;
  }
  return vehicle::default_uncertainty(nominal);
}

Robust make_robust(const TuneArgs& a, const tune::StepExperiment& e) {
  tune::Aggregate how;
  try {
    how = tune::parse_aggregate(a.aggregate);
  } catch (const std::invalid_argument& ex) {
    throw InputError(std::string("--aggregate: ") + ex.what());
  }
  const vehicle::VehicleParams nominal = a.config.empty() ? vehicle::default_params() : vehicle::load_config(a.config);
  const vehicle::Uncertainty u = robust_uncertainty(a, nominal);
  tune::Ensemble ensemble = tune::make_ensemble(nominal, u, static_cast<std::size_t>(a.robust), a.ensemble_seed);
  const bool heave = a.axis == "heave";
  const vehicle::Axis axis = heave ? vehicle::Axis::heave : vehicle::Axis::yaw;
  const std::vector<vehicle::VehicleParams> vehicles = ensemble.vehicles();
  std::vector<tune::PlantCost> plants;
  std::function<double(double, double)> nominal_cost;
  const double step = 0.5;
  const vehicle::PiGains other = heave ? vehicle::paper_yaw_mpa : vehicle::paper_heave_mpa;
  try {
    if (a.evaluator == "linear") {
      const vehicle::LinearModels m = vehicle::linearize(nominal, 1.0);
      nominal_cost = tune::LinearEvaluator(heave ? m.heave : m.yaw, e);
    } else {
      nominal_cost = tune::NonlinearEvaluator(nominal, axis, e, step, 1.0, other);
    }
  } catch (const std::exception& ex) {
    throw InputError(fmt::format("--robust: the nominal vehicle ({}): {}", a.config.empty() ? "built-in" : a.config, ex.what()));
  }
  try {
    plants = a.evaluator == "linear" ? tune::linear_plants(vehicles, axis, e) : tune::nonlinear_plants(vehicles, axis, e, step, 1.0, other);
  } catch (const std::invalid_argument& ex) {
    throw InputError(fmt::format("--robust: {} (ensemble seed {}, uncertainty {})", ex.what(), a.ensemble_seed, u.source));
  }
  return {std::move(ensemble), how, a.config.empty() ? std::string("<built-in microrov.toml>") : a.config, std::move(nominal_cost),
          tune::RobustCost(std::move(plants), how)};
}

// The `robust` object of the JSON: the ensemble, and the best gains on the nominal vehicle and
// over the ensemble.
nlohmann::json robust_json(const Robust& r, const tune::RunResult& best) {
  const std::vector<double> costs = r.cost.costs(best.kp, best.ki);
  const tune::CostSummary sum = tune::summarize(costs);
  return {{"samples", r.ensemble.samples.size()},
          {"seed", r.ensemble.design.seed},
          {"sampling", vehicle::to_string(r.ensemble.uncertainty.sampling)},
          {"aggregate", tune::to_string(r.how)},
          {"uncertainty", r.ensemble.uncertainty.source},
          {"parameters", r.ensemble.uncertainty.parameters.size()},
          {"nominal", r.nominal_source},
          {"nominal_cost", r.nominal_cost(best.kp, best.ki)},
          {"costs", {{"mean", sum.mean}, {"worst", sum.worst}, {"p95", sum.p95}}}};
}

// Which gains of the best run sit on a bound of the search box (the active constraints), or that
// the optimum is interior: a user reads whether a wider --bounds could do better.
std::string active_bounds(const tune::CampaignResult& r) {
  if (!r.best_on_bound) return "interior optimum";
  std::string out;
  auto add = [&](const char* name, double gain) {
    const tune::Bound b = tune::bound_of(gain, r.settings);
    if (b == tune::Bound::interior) return;
    out += fmt::format("{}{} on the {} bound {:g}", out.empty() ? "" : ", ", name, b == tune::Bound::upper ? "upper" : "lower",
                       b == tune::Bound::upper ? r.settings.hi : r.settings.lo);
  };
  add("kp", r.best.kp);
  add("ki", r.best.ki);
  return out + ": a wider --bounds may do better";
}

void print_robust(const Robust& r, const tune::RunResult& best, const std::string& cost_name) {
  const tune::CostSummary sum = tune::summarize(r.cost.costs(best.kp, best.ki));
  fmt::print("robust {} vehicles ({}, ensemble seed {}, {} uncertain parameters from {}), aggregate {}\n",
             r.ensemble.samples.size(), vehicle::to_string(r.ensemble.uncertainty.sampling), r.ensemble.design.seed,
             r.ensemble.uncertainty.parameters.size(), r.ensemble.uncertainty.source, tune::to_string(r.how));
  fmt::print("best gains: {} {:.6g} on the nominal vehicle; over the ensemble mean {:.6g}, worst {:.6g}, p95 {:.6g}\n", cost_name,
             r.nominal_cost(best.kp, best.ki), sum.mean, sum.worst, sum.p95);
}

nlohmann::json campaign_json(const tune::CampaignResult& r, bool with_convergence) {
  nlohmann::json runs = nlohmann::json::array();
  for (const tune::RunResult& run : r.runs) {
    nlohmann::json j{{"seed", run.seed}, {"kp", run.kp}, {"ki", run.ki}, {"cost", run.cost}, {"evaluations", run.evaluations}};
    if (with_convergence) j["convergence"] = run.convergence;
    runs.push_back(j);
  }
  return {{"runs", runs},
          {"best", {{"kp", r.best.kp}, {"ki", r.best.ki}, {"cost", r.best.cost}, {"seed", r.best.seed}, {"on_bound", r.best_on_bound}}},
          {"stats", {{"mean", r.mean}, {"std", r.std}, {"worst", r.worst}}}};
}

// The engineered cost's definition and its terms at the best gains (linear model or vehicle).
nlohmann::json engineered_json(const tune::StepExperiment& e, const tune::EngineeredTerms& t) {
  const tune::EngineeredCost& c = e.engineered;
  return {{"definition", "itae + noise_weight (kp noise_std / command_limit)^2 + effort_weight sum((u - u_final)/command_limit)^2 dt + "
                         "spec_weight sum(max(0, (value - limit)/limit)^2 over Tp, Ts 2 %, %OS)"},
          {"step", c.step},
          {"command_limit", c.command_limit},
          {"noise_std", c.noise_std},
          {"weights", {{"noise", c.noise_weight}, {"effort", c.effort_weight}, {"specs", c.spec_weight}}},
          {"specs", {{"tp_s", c.specs.max_peak_time_s}, {"ts_s", c.specs.max_settling_time_s}, {"os_pct", c.specs.max_overshoot_pct}}},
          {"best_terms",
           {{"itae", t.itae}, {"noise", t.noise}, {"effort", t.effort}, {"specs", t.specs}, {"total", t.total()},
            {"tp_s", t.peak_time_s}, {"ts_s", t.settling_time_s}, {"os_pct", t.overshoot_pct},
            {"peak_command", t.peak_command}, {"saturated", t.saturated}}}};
}

void print_engineered(const tune::StepExperiment& e, const tune::EngineeredTerms& t) {
  const tune::EngineeredCost& c = e.engineered;
  fmt::print("engineered cost: ITAE of a {:g} step through |u| <= {:g} + {:g} (kp {:g} / {:g})^2 noise + {:g} effort + {:g} spec "
             "violations^2 (Tp <= {:g} s, Ts <= {:g} s, %OS <= {:g})\n",
             c.step, c.command_limit, c.noise_weight, c.noise_std, c.command_limit, c.effort_weight, c.spec_weight,
             c.specs.max_peak_time_s, c.specs.max_settling_time_s, c.specs.max_overshoot_pct);
  fmt::print("best terms: itae {:.6g} + noise {:.6g} + effort {:.6g} + specs {:.6g}; Tp {:.3g} s, Ts {:.3g} s, %OS {:.3g}, "
             "peak command {:.3g} of the limit{}\n",
             t.itae, t.noise, t.effort, t.specs, t.peak_time_s, t.settling_time_s, t.overshoot_pct, t.peak_command,
             t.saturated ? " (saturated)" : "");
}

void run(TuneArgs a) {
  if (a.robust_given) {
    if (a.robust < 1) throw InputError("--robust: the ensemble needs at least 1 sample (got " + std::to_string(a.robust) + ")");
    // Every candidate is evaluated on every vehicle: 10^4 vehicles is already days at the default budget.
    if (a.robust > 10000) throw InputError("--robust: " + std::to_string(a.robust) + " vehicles; at most 10000");
    if (!a.model.model.empty() || a.model.num_given || a.model.den_given || !a.model.num.empty() || !a.model.den.empty())
      throw InputError("--robust: the plants are the sampled vehicles (nominal from --config or the built-in); drop --model and --num/--den");
  } else {
    if (a.aggregate_given) throw InputError("--aggregate: only with --robust N");
    if (a.uncertainty_given) throw InputError("--uncertainty: only with --robust N");
    if (a.ensemble_seed_given) throw InputError("--ensemble-seed: only with --robust N");
  }
  settle_axis(a.model, a.axis, a.axis_given, a.force_axis);
  std::optional<lti::TransferFunction> plant;  // the model tuned on, without --robust
  if (!a.robust_given) plant = plant_for(a.model, a.axis);
  tune::CampaignSettings s;
  s.algorithm = a.algorithm;
  s.agents = a.agents;
  s.iterations = a.iterations;
  s.runs = a.runs;
  s.seed = a.seed;
  // Table 3: heave [20, 400], yaw [50, 300].
  s.lo = a.axis == "heave" ? 20.0 : 50.0;
  s.hi = a.axis == "heave" ? 400.0 : 300.0;
  if (!a.bounds.empty()) {
    const std::vector<double> b = parse_numbers(a.bounds, "--bounds");
    if (b.size() != 2 || !(b[0] < b[1])) throw InputError("--bounds: expected LO,HI with LO < HI");
    s.lo = b[0];
    s.hi = b[1];
  }
  if (a.runs < 1) throw InputError("--runs: at least 1");
  if (a.agents < 8) throw InputError("--agents: at least 8");
  if (a.iterations < 1) throw InputError("--iterations: at least 1");
  check_range(a.runs, 1, max_count, "--runs");
  check_range(a.agents, 8, max_count, "--agents");
  check_range(a.iterations, 1, max_count, "--iterations");
  if (!(a.horizon > 0.0)) throw InputError("--horizon: must be positive");
  check_range(a.horizon, 0.0, max_horizon_s, "--horizon", "s");
  if (!(a.dt > 0.0) || a.dt > a.horizon) throw InputError("--dt: must be positive and below the horizon");
  if (a.horizon / a.dt > max_steps)
    throw InputError(fmt::format("--dt: {:g} s is {:g} steps of the {:g} s horizon; at most {:g}", a.dt, a.horizon / a.dt, a.horizon, max_steps));
  bool known = a.algorithm == "all" || a.algorithm == "pso_gen";
  for (const std::string& n : tune::algorithm_names()) known = known || n == a.algorithm;
  if (!known) throw InputError("--algorithm: '" + a.algorithm + "' is not one of mpa, pso, gwo, abc, sa, de, sade, cmaes, pso_gen, all");

  tune::StepExperiment e;
  e.horizon_s = a.horizon;
  e.dt = a.dt;
  try {
    e.cost = tune::parse_cost(a.cost);
  } catch (const std::invalid_argument& ex) {
    throw InputError(std::string("--cost: ") + ex.what());
  }
  if (e.cost == tune::Cost::engineered) {
    // The vehicle's thrusters, sensors and Section 5 specs of the tuned axis (a user plant is
    // held to the axis it is tuned for, --axis).
    const vehicle::VehicleParams p = a.config.empty() ? vehicle::default_params() : vehicle::load_config(a.config);
    e = tune::engineered_experiment(a.axis == "heave" ? vehicle::Axis::heave : vehicle::Axis::yaw, p, e);
  }
  std::function<double(double, double)> cost;
  std::function<tune::EngineeredTerms(double, double)> terms;  // the engineered cost's terms (not with --robust)
  std::optional<Robust> robust;
  if (a.evaluator != "linear" && a.evaluator != "nonlinear")
    throw InputError("--evaluator: '" + a.evaluator + "' is not one of linear, nonlinear");
  if (a.robust_given) {
    robust.emplace(make_robust(a, e));
    cost = robust->cost;
    // An ensemble's cost is N evaluations: one run fills the cores with its batches (measured in
    // docs/robust-tuning.md), and the runs go one after another; under mpirun the batches are
    // split over the ranks, every rank running the same campaign (tune/cluster_bfe.hpp).
    s.parallelism = tune::Parallelism::batch;
    s.bfe = pagmo::bfe{tune::ClusterBfe{scaleout::cluster()}};
  } else if (a.evaluator == "linear") {
    const tune::LinearEvaluator ev(*plant, e);
    cost = ev;
    if (e.cost == tune::Cost::engineered) terms = [ev](double kp, double ki) { return ev.engineered_terms(kp, ki); };
  } else {
    if (!a.model.model.empty() || !a.model.num.empty())
      throw InputError("--model: the nonlinear evaluator tunes the vehicle itself; drop --model and --num/--den");
    const vehicle::VehicleParams p = a.config.empty() ? vehicle::default_params() : vehicle::load_config(a.config);
    const bool heave = a.axis == "heave";
    const tune::NonlinearEvaluator ev(p, heave ? vehicle::Axis::heave : vehicle::Axis::yaw, e, heave ? 0.5 : 0.5, 1.0,
                                      heave ? vehicle::paper_yaw_mpa : vehicle::paper_heave_mpa);
    cost = ev;
    if (e.cost == tune::Cost::engineered) terms = [ev](double kp, double ki) { return ev.engineered_terms(kp, ki); };
  }
  const std::string model = robust ? fmt::format("ensemble:{}", a.robust) : describe(a.model, a.axis);
  const bool root = !robust || scaleout::cluster().is_root();  // only rank 0 prints
  if (a.algorithm == "all") {
    // The same campaign for every algorithm: the comparison table of equal budgets.
    nlohmann::json rows = nlohmann::json::array();
    if (!a.json && root)
      fmt::print("{} loop ({}), {} runs x {} agents x {} iterations each ({} evaluations per run), {}\n", a.axis,
                 model, a.runs, a.agents, a.iterations, 2ull * a.agents * a.iterations, a.cost);
    if (!a.json && root)
      fmt::print("{:<8} {:>10} {:>10} {:>12} {:>12} {:>10} {:>12} {:>8}\n", "method", "best kp", "best ki", "best", "mean", "std",
                 "worst", "seconds");
    for (const std::string& name : tune::algorithm_names()) {
      tune::CampaignSettings si = s;
      si.algorithm = name;
      const auto t0 = std::chrono::steady_clock::now();
      const tune::CampaignResult r = tune::run_campaign(cost, si);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (a.json) {
        nlohmann::json j = campaign_json(r, a.convergence);
        j["algorithm"] = name;
        j["elapsed_s"] = seconds;
        if (robust) j["robust"] = robust_json(*robust, r.best);
        if (terms) j["engineered"] = engineered_json(e, terms(r.best.kp, r.best.ki));
        rows.push_back(j);
      } else if (root) {
        fmt::print("{:<8} {:>10.3f} {:>10.3f} {:>12.6g} {:>12.6g} {:>10.3g} {:>12.6g} {:>8.2f}{}\n", name, r.best.kp, r.best.ki,
                   r.best.cost, r.mean, r.std, r.worst, seconds, r.best_on_bound ? "  on bound" : "");
      }
    }
    if (!root) return;
    if (robust && !a.json)
      fmt::print("robust {} vehicles ({}, ensemble seed {}, uncertainty {}), aggregate {}\n", robust->ensemble.samples.size(),
                 vehicle::to_string(robust->ensemble.uncertainty.sampling), robust->ensemble.design.seed,
                 robust->ensemble.uncertainty.source, tune::to_string(robust->how));
    if (a.json)
      std::cout << io::json_text(nlohmann::json{{"settings", {{"axis", a.axis}, {"model", model}, {"agents", a.agents},
                                                              {"iterations", a.iterations}, {"runs", a.runs}, {"bounds", {s.lo, s.hi}},
                                                              {"cost", a.cost}, {"seed", a.seed}, {"budget_per_run", 2ull * a.agents * a.iterations}}},
                                                {"algorithms", rows}})
                << "\n";
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const tune::CampaignResult r = tune::run_campaign(cost, s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!root) return;

  if (a.json) {
    nlohmann::json j = campaign_json(r, a.convergence);
    j["settings"] = {{"axis", a.axis},        {"model", model},
                     {"algorithm", a.algorithm}, {"agents", a.agents},  {"iterations", a.iterations},
                     {"runs", a.runs},          {"bounds", {s.lo, s.hi}}, {"cost", a.cost},
                     {"horizon_s", a.horizon},  {"dt_s", a.dt},           {"seed", a.seed},
                     {"evaluator", a.evaluator}, {"budget_per_run", 2ull * a.agents * a.iterations}};
    if (robust) j["robust"] = robust_json(*robust, r.best);
    if (terms) j["engineered"] = engineered_json(e, terms(r.best.kp, r.best.ki));
    j["elapsed_s"] = seconds;
    std::cout << io::json_text(j) << "\n";
    return;
  }
  fmt::print("{} on the {} loop ({}), {} runs x {} agents x {} iterations, bounds [{:g}, {:g}], {} over {:g} s\n", a.algorithm,
             a.axis, model, a.runs, a.agents, a.iterations,
             s.lo, s.hi, a.cost, a.horizon);
  fmt::print("{:>6} {:>10} {:>10} {:>12} {:>8}\n", "seed", "kp", "ki", a.cost, "evals");
  for (const tune::RunResult& run : r.runs)
    fmt::print("{:>6} {:>10.3f} {:>10.3f} {:>12.6g} {:>8}\n", run.seed, run.kp, run.ki, run.cost, run.evaluations);
  fmt::print("best   kp = {:.3f}, ki = {:.3f}, {} = {:.6g}  ({})\n", r.best.kp, r.best.ki, a.cost, r.best.cost,
             active_bounds(r));
  fmt::print("stats  mean {:.6g}, std {:.3g}, worst {:.6g}   ({:.2f} s)\n", r.mean, r.std, r.worst, seconds);
  if (robust) print_robust(*robust, r.best, a.cost);
  if (terms) print_engineered(e, terms(r.best.kp, r.best.ki));
}

}  // namespace

void add_tune(CLI::App& app) {
  auto args = std::make_shared<TuneArgs>();
  CLI::App* sub = app.add_subcommand("tune", "Tune the PI gains of one loop with MPA or a pagmo peer (Table 3)");
  CLI::Option* axis = sub->add_option("--axis", args->axis, "heave or yaw (default: the model's loop, else heave)")->default_val("heave");
  sub->add_flag("--force-axis", args->force_axis, "Use the model on --axis even when it models the other loop");
  sub->add_option("--model", args->model.model, "Built-in plant, or an identified model's JSON (default: paper:heave or paper:yaw)");
  CLI::Option* num = sub->add_option("--num", args->model.num, "Plant numerator, descending powers of s");
  CLI::Option* den = sub->add_option("--den", args->model.den, "Plant denominator, descending powers of s");
  sub->add_option("--algorithm", args->algorithm, "mpa, pso, gwo, abc, sa, de, sade, cmaes, pso_gen, or all (a comparison table of the first eight)")->default_val("mpa");
  sub->add_option("--agents", args->agents, "Population size N")->default_val(50);
  sub->add_option("--iterations", args->iterations, "MPA iterations T (every algorithm gets 2 N T evaluations)")->default_val(50);
  sub->add_option("--runs", args->runs, "Seeded runs (seeds S, S+1, ...)")->default_val(10);
  sub->add_option("--bounds", args->bounds, "LO,HI for both gains (default: Table 3's)");
  sub->add_option("--cost", args->cost,
                  "engineered (ITAE through the thrusters' limits + noise + effort + Section 5 specs; the default), "
                  "or the paper's unconstrained itae, iae, ise or itse")
      ->default_val("engineered");
  sub->add_option("--horizon", args->horizon, "Step-response horizon in seconds")->default_val(30.0);
  sub->add_option("--dt", args->dt, "Control period in seconds")->default_val(0.01);
  sub->add_option("--seed", args->seed, "Seed of the first run")->default_val(1);
  sub->add_option("--evaluator", args->evaluator, "linear (the model, fast) or nonlinear (the vehicle)")->default_val("linear");
  sub->add_option("--config", args->config, "Vehicle TOML for the nonlinear evaluator, and the nominal vehicle of --robust");
  CLI::Option* robust = sub->add_option("--robust", args->robust, "Tune over N sampled vehicles (the cost aggregated by --aggregate)");
  CLI::Option* aggregate = sub->add_option("--aggregate", args->aggregate, "mean, worst or cvar:ALPHA (0 <= ALPHA < 1), with --robust")->default_val("mean");
  CLI::Option* uncertainty = sub->add_option("--uncertainty", args->uncertainty,
                                             "Vehicle TOML whose [uncertainty] table --robust samples (default: --config's, else the built-in)");
  CLI::Option* ensemble_seed = sub->add_option("--ensemble-seed", args->ensemble_seed, "Seed of the --robust ensemble")->default_val(1);
  sub->add_flag("--convergence", args->convergence, "Include each run's convergence curve in --json");
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->callback([args, axis, num, den, robust, aggregate, uncertainty, ensemble_seed] {
    args->axis_given = axis->count() > 0;
    args->model.num_given = num->count() > 0;
    args->model.den_given = den->count() > 0;
    args->robust_given = robust->count() > 0;
    args->aggregate_given = aggregate->count() > 0;
    args->uncertainty_given = uncertainty->count() > 0;
    args->ensemble_seed_given = ensemble_seed->count() > 0;
    run(*args);
  });
}

}  // namespace microrov::cli
