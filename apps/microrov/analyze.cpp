#include "analyze.hpp"

#include <fmt/core.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/lti/lti.hpp"
#include "model_option.hpp"

namespace microrov::cli {

namespace {

struct AnalyzeArgs {
  ModelChoice model;
  std::string pi;
  std::string skew = "0";
  double horizon = 30.0;
  double settling = 0.02;
  bool json = false;
};

lti::TransferFunction resolve_model(const AnalyzeArgs& a, std::string& label) {
  const lti::TransferFunction g = plant_from(a.model);
  label = a.model.model.empty() ? "custom" : a.model.model;
  return g;
}

nlohmann::json tf_json(const lti::TransferFunction& g) {
  return {{"num", g.num()}, {"den", g.den()}, {"ts", g.ts()}};
}

nlohmann::json step_json(const lti::StepInfo& s) {
  nlohmann::json j{{"status", lti::to_string(s.status)}};
  const bool ok = s.ok();
  auto val = [&](double x) { return ok ? number(x) : nlohmann::json(nullptr); };
  j["rise_time"] = val(s.rise_time);
  j["peak_time"] = val(s.peak_time);
  j["settling_time"] = val(s.settling_time);
  j["overshoot_pct"] = val(s.overshoot);
  j["undershoot_pct"] = val(s.undershoot);
  j["peak"] = val(s.peak);
  j["settling_min"] = val(s.settling_min);
  j["settling_max"] = val(s.settling_max);
  j["steady_state"] = s.status == lti::StepInfo::Status::unstable ? nlohmann::json(nullptr) : number(s.steady_state);
  return j;
}

std::string fmt_value(double x, const char* unit = "") {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}{}", x, unit);
}

std::string fmt_roots(const lti::Roots& r) {
  std::string s;
  for (const lti::Complex& c : r) {
    if (!s.empty()) s += ", ";
    if (c.imag() == 0.0) s += fmt::format("{:.5g}", c.real());
    else s += fmt::format("{:.5g} {} {:.5g}i", c.real(), c.imag() < 0 ? '-' : '+', std::abs(c.imag()));
  }
  return s.empty() ? "none" : s;
}

void run(const AnalyzeArgs& a) {
  if (!(a.horizon > 0.0)) throw InputError("--horizon: must be a positive number of seconds");
  check_range(a.horizon, 0.0, max_horizon_s, "--horizon", "s");
  if (!(a.settling > 0.0 && a.settling < 1.0)) throw InputError("--settling: must be a fraction in (0, 1)");
  const double skew = parse_number(a.skew, "--skew");
  std::string label;
  const lti::TransferFunction plant = resolve_model(a, label);
  std::optional<std::pair<double, double>> gains;
  lti::TransferFunction controller = lti::TransferFunction::gain(1.0, plant.ts());
  if (!a.pi.empty()) {
    const std::vector<double> k = parse_numbers(a.pi, "--pi");
    if (k.size() != 2) throw InputError("--pi: expected two numbers KP,KI");
    if (plant.is_discrete()) throw InputError("--pi: the PI controller is continuous; give a continuous model");
    gains = {k[0], k[1]};
    controller = lti::pid(k[0], k[1]);
  }
  lti::StepInfoOptions sopt;
  sopt.settling_threshold = a.settling;
  // Numbers the analysis cannot carry (an overflow) are named with where they came from.
  const auto analysed = [&](auto step) {
    try {
      return step();
    } catch (const std::logic_error& e) {
      throw InputError((a.model.model.empty() ? std::string("--num/--den") : a.model.model) + ": the loop cannot be analysed: " + e.what());
    }
  };
  const lti::LoopAnalysis r = analysed([&] { return lti::analyze_loop(plant, controller, sopt); });
  const lti::DiskMargin disk = analysed([&] { return lti::diskmargin(r.open_loop, skew); });
  const double dt = plant.is_discrete() ? plant.ts() : 1e-3;
  const std::optional<double> itae =
      r.closed_loop_stable ? analysed([&] { return std::optional<double>(lti::step_itae(r.closed_loop, a.horizon, dt)); }) : std::nullopt;

  if (a.json) {
    nlohmann::json j;
    j["model"] = tf_json(plant);
    j["model"]["name"] = label;
    j["controller"] = gains ? nlohmann::json{{"type", "pi"}, {"kp", gains->first}, {"ki", gains->second}}
                            : nlohmann::json(nullptr);
    j["plant"] = {{"poles", complex_list(lti::poles(plant))},
                  {"zeros", complex_list(lti::zeros(plant))},
                  {"dcgain", number(lti::dcgain(plant))},
                  {"stable", lti::is_stable(plant)}};
    nlohmann::json gms = nlohmann::json::array(), pms = nlohmann::json::array();
    for (const auto& g : r.margins.gain_margins) gms.push_back({{"w", g.w}, {"gain_margin_db", number(g.gain_db)}});
    for (const auto& p : r.margins.phase_margins) pms.push_back({{"w", p.w}, {"phase_margin_deg", p.phase_deg}});
    j["open_loop"] = tf_json(r.open_loop);
    j["open_loop"].update({{"gain_margin_db", number(r.margins.gain_margin_db)},
                           {"phase_margin_deg", number(r.margins.phase_margin_deg)},
                           {"wcg", number(r.margins.wcg)},
                           {"wcp", number(r.margins.wcp)},
                           {"gain_margins", gms},
                           {"phase_margins", pms}});
    j["open_loop"]["disk_margin"] = disk_margin_json(disk);
    j["open_loop"]["disk_margin"]["skew"] = skew;
    j["closed_loop"] = tf_json(r.closed_loop);
    j["closed_loop"].update({{"poles", complex_list(r.closed_loop_poles)},
                             {"stable", r.closed_loop_stable},
                             {"step", step_json(r.step)},
                             {"itae", number(itae)},
                             {"itae_horizon", a.horizon},
                             {"settling_threshold", a.settling}});
    std::cout << io::json_text(j) << "\n";
    return;
  }
  fmt::print("model        {}  G(s) = {}\n", label, plant.to_string());
  if (gains) fmt::print("controller   PI  kp = {:g}, ki = {:g}\n", gains->first, gains->second);
  fmt::print("plant poles  {}\n", fmt_roots(lti::poles(plant)));
  fmt::print("\nopen loop    gain margin  {} dB{}\n", fmt_value(r.margins.gain_margin_db),
             r.margins.wcg ? fmt::format(" at {:.4g} rad/s", *r.margins.wcg) : std::string(" (no phase crossover)"));
  fmt::print("             phase margin {} deg{}\n", fmt_value(r.margins.phase_margin_deg),
             r.margins.wcp ? fmt::format(" at {:.4g} rad/s", *r.margins.wcp) : std::string(" (no gain crossover)"));
  if (disk.frequency)
    fmt::print("             disk margin  alpha {:.4g}: gain [{}, {}] dB, phase \u00b1{:.4g} deg at {} rad/s{}\n", disk.alpha,
               fmt_value(disk.gain_margin_low_db()), fmt_value(disk.gain_margin_high_db()), disk.phase_margin_deg,
               fmt_value(*disk.frequency), skew == 0.0 ? "" : fmt::format(" (skew {:g})", skew));
  else
    fmt::print("             disk margin  alpha 0 (the closed loop is unstable)\n");
  fmt::print("\nclosed loop  poles  {}\n", fmt_roots(r.closed_loop_poles));
  fmt::print("             {}\n", r.closed_loop_stable ? "stable" : "UNSTABLE");
  if (r.step.ok()) {
    fmt::print("  step       rise time     {} s\n", fmt_value(r.step.rise_time));
    fmt::print("             peak time     {} s\n", fmt_value(r.step.peak_time));
    fmt::print("             settling time {} s ({:g} % band)\n", fmt_value(r.step.settling_time), 100 * a.settling);
    fmt::print("             overshoot     {} %\n", fmt_value(r.step.overshoot));
    fmt::print("             steady state  {}\n", fmt_value(r.step.steady_state));
  } else {
    fmt::print("  step       {}\n", lti::to_string(r.step.status));
  }
  if (itae) fmt::print("             ITAE          {} (unit step, {:g} s)\n", fmt_value(*itae), a.horizon);
}

}  // namespace

void add_analyze(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* sub = app.add_subcommand("analyze", "Poles, margins and closed-loop step response of a model");
  sub->add_option("--model", args->model.model,
                  "Built-in model (paper:heave, paper:yaw, paper:coupled-tf, paper:coupled-armax) or an identified model's JSON");
  CLI::Option* num = sub->add_option("--num", args->model.num, "Numerator coefficients, descending powers (\"b0 b1 ...\")");
  CLI::Option* den = sub->add_option("--den", args->model.den, "Denominator coefficients, descending powers (\"a0 a1 ...\")");
  sub->add_option("--ts", args->model.ts, "Sample time in seconds for a discrete --num/--den model (0 = continuous)");
  sub->add_option("--pi", args->pi, "PI controller gains KP,KI in the loop (unity feedback)");
  sub->add_option("--skew", args->skew, "Skew sigma of the disk margin (0: balanced; > 0 favours gain increase)")->default_val("0");
  sub->add_option("--horizon", args->horizon, "ITAE horizon in seconds")->default_val(30.0);
  sub->add_option("--settling", args->settling, "Settling band as a fraction of the peak error")->default_val(0.02);
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->callback([args, num, den] {
    args->model.num_given = num->count() > 0;
    args->model.den_given = den->count() > 0;
    run(*args);
  });
}

}  // namespace microrov::cli
