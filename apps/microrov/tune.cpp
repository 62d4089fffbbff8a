#include "tune.hpp"

#include <fmt/core.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "microrov/tune/campaign.hpp"
#include "microrov/tune/evaluator.hpp"
#include "microrov/vehicle/config.hpp"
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
  std::string cost = "itae";
  double horizon = 30.0;
  double dt = 0.01;
  std::uint64_t seed = 1;
  std::string evaluator = "linear";
  std::string config;
  bool convergence = false;
  bool json = false;
};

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

void run(TuneArgs a) {
  settle_axis(a.model, a.axis, a.axis_given, a.force_axis);
  const lti::TransferFunction plant = plant_for(a.model, a.axis);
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
  if (!(a.horizon > 0.0)) throw InputError("--horizon: must be positive");
  if (!(a.dt > 0.0) || a.dt > a.horizon) throw InputError("--dt: must be positive and below the horizon");
  bool known = a.algorithm == "all";
  for (const std::string& n : tune::algorithm_names()) known = known || n == a.algorithm;
  if (!known) throw InputError("--algorithm: '" + a.algorithm + "' is not one of mpa, pso, gwo, abc, sa, de, sade, cmaes, all");

  tune::StepExperiment e;
  e.horizon_s = a.horizon;
  e.dt = a.dt;
  try {
    e.cost = tune::parse_cost(a.cost);
  } catch (const std::invalid_argument& ex) {
    throw InputError(std::string("--cost: ") + ex.what());
  }
  std::function<double(double, double)> cost;
  if (a.evaluator == "linear") {
    cost = tune::LinearEvaluator(plant, e);
  } else if (a.evaluator == "nonlinear") {
    if (!a.model.model.empty() || !a.model.num.empty())
      throw InputError("--model: the nonlinear evaluator tunes the vehicle itself; drop --model and --num/--den");
    const vehicle::VehicleParams p = a.config.empty() ? vehicle::default_params() : vehicle::load_config(a.config);
    const bool heave = a.axis == "heave";
    cost = tune::NonlinearEvaluator(p, heave ? vehicle::Axis::heave : vehicle::Axis::yaw, e, heave ? 0.5 : 0.5, 1.0,
                                    heave ? vehicle::paper_yaw_mpa : vehicle::paper_heave_mpa);
  } else {
    throw InputError("--evaluator: '" + a.evaluator + "' is not one of linear, nonlinear");
  }
  if (a.algorithm == "all") {
    // The same campaign for every algorithm: the comparison table of equal budgets.
    nlohmann::json rows = nlohmann::json::array();
    if (!a.json)
      fmt::print("{} loop ({}), {} runs x {} agents x {} iterations each ({} evaluations per run), {}\n", a.axis,
                 describe(a.model, a.axis), a.runs, a.agents, a.iterations, 2ull * a.agents * a.iterations, a.cost);
    if (!a.json)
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
        rows.push_back(j);
      } else {
        fmt::print("{:<8} {:>10.3f} {:>10.3f} {:>12.6g} {:>12.6g} {:>10.3g} {:>12.6g} {:>8.2f}{}\n", name, r.best.kp, r.best.ki,
                   r.best.cost, r.mean, r.std, r.worst, seconds, r.best_on_bound ? "  on bound" : "");
      }
    }
    if (a.json)
      std::cout << nlohmann::json{{"settings", {{"axis", a.axis}, {"model", describe(a.model, a.axis)}, {"agents", a.agents},
                                                {"iterations", a.iterations}, {"runs", a.runs}, {"bounds", {s.lo, s.hi}},
                                                {"cost", a.cost}, {"seed", a.seed}, {"budget_per_run", 2ull * a.agents * a.iterations}}},
                                  {"algorithms", rows}}
                       .dump(2)
                << "\n";
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const tune::CampaignResult r = tune::run_campaign(cost, s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (a.json) {
    nlohmann::json j = campaign_json(r, a.convergence);
    j["settings"] = {{"axis", a.axis},        {"model", describe(a.model, a.axis)},
                     {"algorithm", a.algorithm}, {"agents", a.agents},  {"iterations", a.iterations},
                     {"runs", a.runs},          {"bounds", {s.lo, s.hi}}, {"cost", a.cost},
                     {"horizon_s", a.horizon},  {"dt_s", a.dt},           {"seed", a.seed},
                     {"evaluator", a.evaluator}, {"budget_per_run", 2ull * a.agents * a.iterations}};
    j["elapsed_s"] = seconds;
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{} on the {} loop ({}), {} runs x {} agents x {} iterations, bounds [{:g}, {:g}], {} over {:g} s\n", a.algorithm,
             a.axis, describe(a.model, a.axis), a.runs, a.agents, a.iterations,
             s.lo, s.hi, a.cost, a.horizon);
  fmt::print("{:>6} {:>10} {:>10} {:>12} {:>8}\n", "seed", "kp", "ki", a.cost, "evals");
  for (const tune::RunResult& run : r.runs)
    fmt::print("{:>6} {:>10.3f} {:>10.3f} {:>12.6g} {:>8}\n", run.seed, run.kp, run.ki, run.cost, run.evaluations);
  fmt::print("best   kp = {:.3f}, ki = {:.3f}, {} = {:.6g}{}\n", r.best.kp, r.best.ki, a.cost, r.best.cost,
             r.best_on_bound ? "  (on a bound of the search box)" : "");
  fmt::print("stats  mean {:.6g}, std {:.3g}, worst {:.6g}   ({:.2f} s)\n", r.mean, r.std, r.worst, seconds);
}

}  // namespace

void add_tune(CLI::App& app) {
  auto args = std::make_shared<TuneArgs>();
  CLI::App* sub = app.add_subcommand("tune", "Tune the PI gains of one loop with MPA or a pagmo peer (Table 3)");
  CLI::Option* axis = sub->add_option("--axis", args->axis, "heave or yaw (default: the model's loop, else heave)")->default_val("heave");
  sub->add_flag("--force-axis", args->force_axis, "Use the model on --axis even when it models the other loop");
  sub->add_option("--model", args->model.model, "Built-in plant, or an identified model's JSON (default: paper:heave or paper:yaw)");
  sub->add_option("--num", args->model.num, "Plant numerator, descending powers of s");
  sub->add_option("--den", args->model.den, "Plant denominator, descending powers of s");
  sub->add_option("--algorithm", args->algorithm, "mpa, pso, gwo, abc, sa, de, sade, cmaes, or all (a comparison table)")->default_val("mpa");
  sub->add_option("--agents", args->agents, "Population size N")->default_val(50);
  sub->add_option("--iterations", args->iterations, "MPA iterations T (every algorithm gets 2 N T evaluations)")->default_val(50);
  sub->add_option("--runs", args->runs, "Seeded runs (seeds S, S+1, ...)")->default_val(10);
  sub->add_option("--bounds", args->bounds, "LO,HI for both gains (default: Table 3's)");
  sub->add_option("--cost", args->cost, "itae, iae, ise or itse")->default_val("itae");
  sub->add_option("--horizon", args->horizon, "Step-response horizon in seconds")->default_val(30.0);
  sub->add_option("--dt", args->dt, "Control period in seconds")->default_val(0.01);
  sub->add_option("--seed", args->seed, "Seed of the first run")->default_val(1);
  sub->add_option("--evaluator", args->evaluator, "linear (the model, fast) or nonlinear (the vehicle)")->default_val("linear");
  sub->add_option("--config", args->config, "Vehicle TOML for the nonlinear evaluator");
  sub->add_flag("--convergence", args->convergence, "Include each run's convergence curve in --json");
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->callback([args, axis] {
    args->axis_given = axis->count() > 0;
    run(*args);
  });
}

}  // namespace microrov::cli
