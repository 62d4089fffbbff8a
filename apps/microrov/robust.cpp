#include "robust.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "lti_json.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/lti/robustness.hpp"
#include "microrov/vehicle/coupled_loop.hpp"
#include "reproduce_pipeline.hpp"
#include "robust_ensemble.hpp"

namespace microrov::cli {

namespace {

using nlohmann::json;

struct RobustArgs {
  std::string plant, controller;
  std::string models = "paper", controller_set = "mpa";
  std::string heave_pi, yaw_pi, ff = "0", skew = "0";
  std::uint64_t seed = 1;
  bool json = false;
  std::vector<std::string> vehicle_options_given;  // names of the built-in vehicle's options on the command line
  EnsembleArgs ensemble;
  std::vector<std::string> ensemble_options_given;
};

// The loop to analyse and what it was made of.
struct Loop {
  lti::StateSpace plant, controller;
  std::vector<std::string> channels;  // names of the loops, in order
  json inputs = json::object();       // merged into the JSON output
  std::vector<std::string> header;    // the text output's first lines
};

std::string states(Eigen::Index n, const char* what = "state") { return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s"); }

std::string sample_time_text(double ts) { return ts > 0.0 ? fmt::format("discrete, ts = {:g} s", ts) : std::string("continuous"); }

json model_size(const lti::StateSpace& m) {
  return {{"states", m.order()}, {"inputs", m.inputs()}, {"outputs", m.outputs()}, {"ts", m.ts}};
}

std::string form_text(const std::string& form) {
  return form == "state_space" ? "state space" : form == "transfer_matrix" ? "transfer matrix (realised minimally)" : "diagonal PI";
}

Loop from_files(const RobustArgs& a) {
  if (!a.vehicle_options_given.empty())
    throw InputError(a.vehicle_options_given.front() + ": an option of the built-in vehicle; not with --plant/--controller");
  const LtiFile p = read_lti_json(a.plant, false);
  const Eigen::Index n = p.model.outputs();
  if (p.model.inputs() != n)
    throw InputError(fmt::format("{}: the plant has {} inputs and {} outputs; robust needs a square plant", a.plant, p.model.inputs(), n));
  const LtiFile k = read_lti_json(a.controller, true);
  if (k.form == "pi" && k.model.inputs() != n)
    throw InputError(fmt::format("{}: pi has {} channels, the plant ({}) has {}", a.controller, k.model.inputs(), a.plant, n));
  if (k.model.inputs() != n || k.model.outputs() != n)
    throw InputError(fmt::format("{}: the controller has {} inputs and {} outputs, the plant ({}) needs {} and {}", a.controller,
                                 k.model.inputs(), k.model.outputs(), a.plant, n, n));
  if (k.model.ts != p.model.ts)
    throw InputError(k.form == "pi" ? fmt::format("{}: the PI form is continuous, {} has ts {:g}", a.controller, a.plant, p.model.ts)
                                    : fmt::format("{}: ts is {:g}, {} has ts {:g}: the plant and the controller must share one sample time",
                                                  a.controller, k.model.ts, a.plant, p.model.ts));
  Loop l{p.model, k.model, {}, json::object(), {}};
  for (Eigen::Index i = 0; i < n; ++i) l.channels.push_back(std::to_string(i + 1));
  l.inputs["plant"] = model_size(p.model);
  l.inputs["plant"].update({{"source", a.plant}, {"form", p.form}});
  l.inputs["controller"] = model_size(k.model);
  l.inputs["controller"].update({{"source", a.controller}, {"form", k.form}});
  if (k.form == "pi") l.inputs["controller"]["pi"] = k.pi;
  l.header.push_back(fmt::format("plant       {}: {}, {} x {}, {}, {}", a.plant, form_text(p.form), n, n, states(p.model.order()),
                                 sample_time_text(p.model.ts)));
  std::string gains;
  if (k.form == "pi")
    for (const json& g : k.pi) gains += fmt::format("{}{:g},{:g}", gains.empty() ? " (kp,ki: " : "; ", g["kp"].get<double>(), g["ki"].get<double>());
  l.header.push_back(fmt::format("controller  {}: {}, {} x {}, {}{}", a.controller, form_text(k.form), n, n, states(k.model.order()),
                                 gains.empty() ? "" : gains + ")"));
  return l;
}

json gains_json(vehicle::PiGains g, const std::string& source) { return {{"kp", g.kp}, {"ki", g.ki}, {"source", source}}; }

// The built-in vehicle's models and gains: given, or designed by the pipeline.
struct VehicleGains {
  vehicle::CoupledModels models = vehicle::paper_coupled_models();
  vehicle::PiGains heave, yaw;
  double ff = 0.0;
  bool ff_auto = false, pipeline = false;
  std::string heave_source = "given", yaw_source = "given";
};

VehicleGains resolve_gains(const RobustArgs& a) {
  if (a.models != "paper" && a.models != "identified") throw InputError("--models: '" + a.models + "' is not paper or identified");
  if (a.controller_set != "mprl" && a.controller_set != "mpa")
    throw InputError("--controller-set: '" + a.controller_set + "' is not mprl or mpa");
  std::optional<vehicle::PiGains> heave, yaw;
  if (!a.heave_pi.empty()) heave = parse_gains(a.heave_pi, "--heave-pi", {});
  if (!a.yaw_pi.empty()) yaw = parse_gains(a.yaw_pi, "--yaw-pi", {});
  VehicleGains g;
  g.ff_auto = a.ff == "auto";
  const double ff_given = g.ff_auto ? 0.0 : parse_number(a.ff, "--ff");
  const std::string set_label = a.controller_set == "mprl" ? "MPRL" : "MPA";
  const std::string designed = fmt::format("{} design on the {} models, seed {}", set_label, a.models, a.seed);

  double ff_designed = 0.0;
  g.pipeline = a.models == "identified" || !heave || !yaw;
  if (g.pipeline) {
    ReproduceSettings s;
    s.models = a.models;
    s.peers = false;
    s.figures = false;
    s.verify = false;
    s.seed = a.seed;
    const Results r = run_pipeline(s, [](const std::string&, double) {});
    if (a.models == "identified") {
      for (const char* key : {"heave", "yaw", "coupling_tf"}) {
        const IdentifiedModel* m = find_identified(r, key);
        if (!m || !m->has_continuous) throw std::runtime_error(std::string("identification: no continuous ") + key + " model");
      }
      g.models = {find_identified(r, "heave")->continuous, find_identified(r, "yaw")->continuous,
                  find_identified(r, "coupling_tf")->continuous};
    }
    const std::size_t row = a.controller_set == "mprl" ? 0 : 1;
    const ModeResults& mode = r.modes.front();
    if (!heave) heave = vehicle::PiGains{mode.heave.loops[row].kp, mode.heave.loops[row].ki}, g.heave_source = designed;
    if (!yaw) yaw = vehicle::PiGains{mode.yaw.loops[row].kp, mode.yaw.loops[row].ki}, g.yaw_source = designed;
    ff_designed = r.feed_forward;
  } else {
    // As the pipeline's feed-forward on the paper's models: eq 17 over eq 29 at s = 0.
    ff_designed = -lti::dcgain(vehicle::paper_coupled_tf()) / lti::dcgain(vehicle::paper_yaw());
  }
  g.heave = *heave;
  g.yaw = *yaw;
  g.ff = g.ff_auto ? ff_designed : ff_given;
  return g;
}

json gains_json(const VehicleGains& g, const RobustArgs& a) {
  return {{"heave_pi", gains_json(g.heave, g.heave_source)},
          {"yaw_pi", gains_json(g.yaw, g.yaw_source)},
          {"ff", g.ff},
          {"ff_source", g.ff_auto ? "auto" : "given"},
          {"controller_set", a.controller_set},
          {"models", a.models},
          {"seed", a.seed},
          {"pipeline_run", g.pipeline}};
}

Loop from_vehicle(const RobustArgs& a) {
  const VehicleGains g = resolve_gains(a);
  const vehicle::CoupledModels& models = g.models;
  const std::optional<vehicle::PiGains> heave = g.heave, yaw = g.yaw;
  const double ff = g.ff;
  const bool ff_auto = g.ff_auto, pipeline = g.pipeline;
  const std::string &heave_source = g.heave_source, &yaw_source = g.yaw_source;
  Loop l{vehicle::coupled_plant(models), vehicle::decentralised_pi(*heave, *yaw, ff), {"heave", "yaw"}, json::object(), {}};
  const std::string eqs = a.models == "paper" ? "the paper's eqs 30, 29, 17" : "identified from the virtual pool";
  l.inputs["plant"] = model_size(l.plant);
  l.inputs["plant"].update({{"source", "vehicle"},
                            {"description", "outputs [z, psi], inputs [u_heave, u_yaw]: [[heave, 0], [coupling, yaw]], " + eqs}});
  l.inputs["controller"] = model_size(l.controller);
  l.inputs["controller"].update({{"source", "vehicle"}, {"form", "decentralised_pi"}});
  l.inputs["models"] = a.models;
  l.inputs["controller_set"] = a.controller_set;
  l.inputs["heave_pi"] = gains_json(*heave, heave_source);
  l.inputs["yaw_pi"] = gains_json(*yaw, yaw_source);
  l.inputs["ff"] = ff;
  l.inputs["ff_source"] = ff_auto ? "auto" : "given";
  l.inputs["seed"] = a.seed;
  l.inputs["pipeline_run"] = pipeline;
  l.header.push_back(fmt::format("plant       vehicle heave-yaw loop, 2 x 2, {} ({})", states(l.plant.order()), eqs));
  l.header.push_back(fmt::format("controller  heave PI {:g},{:g} ({}), yaw PI {:g},{:g} ({}), feed-forward {:.6g}{}", heave->kp, heave->ki,
                                 heave_source, yaw->kp, yaw->ki, yaw_source, ff, ff_auto ? " (auto)" : ""));
  return l;
}

constexpr const char* multiloop_note =
    "alpha = 1 / mu_upper_bound: mu's D-scaling upper bound over frequency, so alpha is a guaranteed margin "
    "(the bound's infimum equals mu for up to three channels; it is found exactly for two, by descent for more); "
    "mu_lower_bound is the spectral-radius bound at the same frequency";

json multiloop_json(const lti::MultiloopMargin& m) {
  json j = disk_margin_json(m.margin);
  j["mu_upper_bound"] = number(m.mu_upper);
  j["mu_lower_bound"] = number(m.mu_lower);
  j["certified"] = m.certified;
  j["note"] = multiloop_note;
  return j;
}

json peak_json(const lti::PeakGain& p) { return {{"value", number(p.value)}, {"frequency", number(p.frequency)}}; }

std::string num_text(double x) {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", x);
}

std::string margin_row(const std::string& label, const lti::DiskMargin& m) {
  const std::string gain = "[" + num_text(m.gain_margin_low_db()) + ", " + num_text(m.gain_margin_high_db()) + "]";
  return fmt::format("  {:<20} {:>8}  {:>18}  {:>8}  {:>10}", label, num_text(m.alpha), gain, num_text(m.phase_margin_deg),
                     m.frequency ? num_text(*m.frequency) : std::string("-"));
}

void print_text(const Loop& l, const lti::LoopRobustness& r, double skew) {
  for (const std::string& h : l.header) fmt::print("{}\n", h);
  fmt::print("skew        {:g}{}\n", skew, skew == 0.0 ? " (balanced disk)" : "");
  fmt::print("closed loop {} ({})\n\n", r.stable ? "stable" : "UNSTABLE", states(r.poles.size(), "pole"));
  fmt::print("disk margins (negative feedback, u = K (r - y))\n");
  fmt::print("  {:<20} {:>8}  {:>18}  {:>8}  {:>10}\n", "", "alpha", "gain (dB)", "+/- deg", "at (rad/s)");
  for (std::size_t i = 0; i < l.channels.size(); ++i)
    fmt::print("{}\n", margin_row("input  " + l.channels[i], r.input_loop_at_a_time[i]));
  for (std::size_t i = 0; i < l.channels.size(); ++i)
    fmt::print("{}\n", margin_row("output " + l.channels[i], r.output_loop_at_a_time[i]));
  fmt::print("{}\n", margin_row("multiloop input", r.input_multiloop.margin));
  fmt::print("{}\n", margin_row("multiloop output", r.output_multiloop.margin));
  if (r.stable)
    fmt::print("  (multiloop alpha = 1 / mu's upper bound: input mu <= {}{}, output mu <= {}{})\n", num_text(r.input_multiloop.mu_upper),
               r.input_multiloop.certified ? " certified" : "", num_text(r.output_multiloop.mu_upper),
               r.output_multiloop.certified ? " certified" : "");
  fmt::print("\npeaks\n");
  auto peak = [](const char* name, const lti::PeakGain& p) {
    fmt::print("  {:<20} {:>8}  at {} rad/s\n", name, num_text(p.value), num_text(p.frequency));
  };
  peak("Ms  (S_o)", r.sensitivity_peak);
  peak("Mt  (T_o)", r.complementary_peak);
  peak("KS  (K S_o)", r.control_peak);
  fmt::print("\n");
  if (!r.stable) {
    fmt::print("The closed loop is unstable: every disk margin is 0.\n");
    return;
  }
  double worst = std::numeric_limits<double>::infinity();
  for (const auto* side : {&r.input_loop_at_a_time, &r.output_loop_at_a_time})
    for (const lti::DiskMargin& m : *side) worst = std::min(worst, m.alpha);
  const double multi = std::min(r.input_multiloop.margin.alpha, r.output_multiloop.margin.alpha);
  if (multi < worst * (1.0 - 1e-6))
    fmt::print("The multiloop margin (alpha {}) is smaller than the worst loop-at-a-time margin (alpha {}): perturbing the "
               "channels together is worse than any one alone.\n",
               num_text(multi), num_text(worst));
  else
    fmt::print("The multiloop margin (alpha {}) is not smaller than the worst loop-at-a-time margin (alpha {}): the channels "
               "do not make simultaneous perturbations worse.\n",
               num_text(multi), num_text(worst));
}

void run(const RobustArgs& a) {
  const bool ensemble = std::find(a.ensemble_options_given.begin(), a.ensemble_options_given.end(), "--ensemble") !=
                        a.ensemble_options_given.end();
  if (!ensemble && !a.ensemble_options_given.empty())
    throw InputError(a.ensemble_options_given.front() + ": an option of --ensemble N");
  if (ensemble) {
    if (!a.plant.empty() || !a.controller.empty())
      throw InputError("--ensemble: flies the built-in vehicle's loop; not with --plant/--controller");
    const VehicleGains g = resolve_gains(a);
    EnsembleArgs e = a.ensemble;
    e.json = a.json;
    run_ensemble(e, {g.heave, g.yaw, g.ff}, gains_json(g, a));
    return;
  }
  const double skew = parse_number(a.skew, "--skew");
  if (a.plant.empty() != a.controller.empty())
    throw InputError(std::string(a.plant.empty() ? "--plant" : "--controller") +
                     ": give both --plant and --controller, or neither for the built-in vehicle");
  const Loop l = a.plant.empty() ? from_vehicle(a) : from_files(a);
  lti::LoopRobustness r;
  try {
    r = lti::robustness(l.plant, l.controller, skew);
  } catch (const std::logic_error& e) {  // I + D_P D_K singular (not well posed), or numbers that overflow
    throw InputError((a.plant.empty() ? std::string("the loop") : a.plant + ", " + a.controller) + ": " + e.what());
  }
  if (a.json) {
    json j = l.inputs;
    j["skew"] = skew;
    j["stable"] = r.stable;
    j["poles"] = complex_list(lti::Roots(r.poles.data(), r.poles.data() + r.poles.size()));
    json in = json::array(), out = json::array();
    for (const lti::DiskMargin& m : r.input_loop_at_a_time) in.push_back(disk_margin_json(m));
    for (const lti::DiskMargin& m : r.output_loop_at_a_time) out.push_back(disk_margin_json(m));
    j["channels"] = l.channels;
    j["loop_at_a_time"] = {{"input", in}, {"output", out}};
    j["multiloop"] = {{"input", multiloop_json(r.input_multiloop)}, {"output", multiloop_json(r.output_multiloop)}};
    j["peaks"] = {{"sensitivity", peak_json(r.sensitivity_peak)},
                  {"complementary", peak_json(r.complementary_peak)},
                  {"control", peak_json(r.control_peak)}};
    std::cout << io::json_text(j) << "\n";
    return;
  }
  print_text(l, r, skew);
}

}  // namespace

void add_robust(CLI::App& app) {
  auto args = std::make_shared<RobustArgs>();
  CLI::App* sub = app.add_subcommand("robust", "Disk margins (loop at a time, multiloop) and sensitivity peaks of a square MIMO loop");
  sub->add_option("--plant", args->plant, "Plant P as JSON: state space {A, B, C, D, ts} or transfer matrix {tf, ts}");
  sub->add_option("--controller", args->controller,
                  "Controller K as JSON: state space, transfer matrix or diagonal PI {pi: [{kp, ki}, ..]}; the loop is feedback(P K, I)");
  std::vector<CLI::Option*> vehicle;
  vehicle.push_back(sub->add_option("--models", args->models, "Built-in vehicle: paper (eqs 30, 29, 17) or identified")->default_val("paper"));
  vehicle.push_back(sub->add_option("--heave-pi", args->heave_pi, "Built-in vehicle: heave PI gains KP,KI (default: designed)"));
  vehicle.push_back(sub->add_option("--yaw-pi", args->yaw_pi, "Built-in vehicle: yaw PI gains KP,KI (default: designed)"));
  vehicle.push_back(sub->add_option("--ff", args->ff, "Built-in vehicle: heave->yaw feed-forward gain, or auto")->default_val("0"));
  vehicle.push_back(sub->add_option("--controller-set", args->controller_set, "Built-in vehicle: designed gains of mprl or mpa")->default_val("mpa"));
  vehicle.push_back(sub->add_option("--seed", args->seed, "Built-in vehicle: seed of the designs and of the virtual pool")->default_val(1));
  sub->add_option("--skew", args->skew, "Disk skew sigma (0: balanced; > 0 favours gain increase)")->default_val("0");
  sub->add_flag("--json", args->json, "Print one JSON object");
  EnsembleArgs& e = args->ensemble;
  const std::vector<CLI::Option*> ensemble{
      sub->add_option("--ensemble", e.size, "Fly the gains on N uncertain vehicles (nonlinear, Scenarios I and II, steps)")
          ->check(CLI::Validator([](const std::string& v) { return v.rfind('-', 0) == 0 ? std::string("at least 1 vehicle") : std::string(); }, "N")),
      sub->add_option("--config", e.config, "Ensemble: the nominal vehicle TOML (default: the built-in MicroROV)"),
      sub->add_option("--uncertainty", e.uncertainty,
                      "Ensemble: a TOML with an [uncertainty] table (default: --config's own, else the built-in)"),
      sub->add_option("--sampling", e.sampling, "Ensemble: latin_hypercube or monte_carlo (default: the table's)"),
      sub->add_option("--ensemble-seed", e.seed, "Ensemble: seed of the samples and their sensors")->default_val(1),
      sub->add_option("--csv", e.csv, "Ensemble: write every sample (parameters, metrics, verdicts) to this CSV"),
      sub->add_option("--worst-dir", e.worst_dir, "Ensemble: write the worst samples here as vehicle TOMLs that simulate replays"),
      sub->add_option("--worst", e.worst, "Ensemble: how many worst samples to report")->default_val(3),
      sub->add_option("--threads", e.threads, "Ensemble: threads (0: one per core)")->default_val(0)};
  sub->callback([args, vehicle, ensemble] {
    args->vehicle_options_given.clear();
    args->ensemble_options_given.clear();
    for (const CLI::Option* o : vehicle)
      if (o->count() > 0) args->vehicle_options_given.push_back(o->get_name());
    for (const CLI::Option* o : ensemble)
      if (o->count() > 0) args->ensemble_options_given.push_back(o->get_name());
    run(*args);
  });
}

}  // namespace microrov::cli
