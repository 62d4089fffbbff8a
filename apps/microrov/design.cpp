#include "design.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/lti/loop_analysis.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/tune/mprl.hpp"
#include "model_option.hpp"
#include "specs_option.hpp"

namespace microrov::cli {

namespace {

struct DesignArgs {
  std::string method = "mprl";
  std::string axis = "heave";
  bool axis_given = false, force_axis = false;
  ModelChoice model;
  std::string kp_range, ki_range;
  unsigned grid = 60;
  SpecsChoice specs;
  bool json = false;
};

std::pair<double, double> range(const std::string& text, const std::string& what, std::pair<double, double> fallback) {
  if (text.empty()) return fallback;
  const std::vector<double> v = parse_numbers(text, what);
  if (v.size() != 2 || !(v[0] < v[1]) || v[0] < 0.0) throw InputError(what + ": expected LO,HI with 0 <= LO < HI");
  return {v[0], v[1]};
}

nlohmann::json verdict_json(const control::AxisVerdict& v, bool pm_rule) {
  return {{"stable", v.stable},           {"peak_time", v.peak_time},
          {"overshoot", v.overshoot},     {"settling_time", v.settling_time},
          {"gain_margin", v.gain_margin}, {"phase_margin", v.required_phase_margin}, {"phase_margin_60", v.phase_margin},
          {"all_time_domain", v.stable && v.peak_time && v.overshoot && v.settling_time}, {"phase_margin_rule_this_axis", pm_rule}};
}

void run(DesignArgs a) {
  if (a.method != "mprl") throw InputError("--method: '" + a.method + "' is not supported (use mprl)");
  if (a.grid < 2 || a.grid > 400) throw InputError("--grid: between 2 and 400 points per gain");
  settle_axis(a.model, a.axis, a.axis_given, a.force_axis);
  const lti::TransferFunction plant = plant_for(a.model, a.axis);
  const bool heave = a.axis == "heave";
  tune::MprlOptions o;
  const ResolvedSpecs specs = resolve_specs(a.specs, a.axis);
  o.specs = specs.specs;
  const auto kp = range(a.kp_range, "--kp-range", heave ? std::pair{20.0, 1000.0} : std::pair{20.0, 600.0});
  const auto ki = range(a.ki_range, "--ki-range", {1.0, 300.0});
  o.kp_lo = kp.first;
  o.kp_hi = kp.second;
  o.ki_lo = ki.first;
  o.ki_hi = ki.second;
  o.kp_steps = o.ki_steps = a.grid;
  const tune::MprlResult r = tune::mprl(plant, o);
  const tune::GridPoint& c = r.choice;
  const control::AxisVerdict v = control::check({c.stable, c.peak_time, c.overshoot, c.settling_time, c.gain_margin_db, c.phase_margin_deg}, o.specs);

  if (a.json) {
    nlohmann::json grid = nlohmann::json::array();
    for (const tune::GridPoint& g : r.grid)
      grid.push_back({g.kp, g.ki, g.stable, number(g.peak_time), number(g.settling_time), number(g.overshoot), number(g.phase_margin_deg)});
    nlohmann::json contours = nlohmann::json::array();
    for (const tune::Contour& ct : r.contours) contours.push_back({{"quantity", ct.quantity}, {"level", ct.level}, {"lines", ct.lines}});
    nlohmann::json j{{"method", "mprl"},
                     {"axis", a.axis},
                     {"model", describe(a.model, a.axis)},
                     {"specs", specs.json},
                     {"gains", {{"kp", c.kp}, {"ki", c.ki}}},
                     {"feasible", r.feasible},
                     {"max_slack", number(r.max_slack)},
                     {"performance", {{"peak_time", number(c.peak_time)}, {"settling_time", number(c.settling_time)},
                                      {"overshoot_pct", number(c.overshoot)}, {"phase_margin_deg", number(c.phase_margin_deg)},
                                      {"gain_margin_db", number(c.gain_margin_db)}, {"slack", number(c.slack)}}},
                     {"verdict", verdict_json(v, v.phase_margin)},
                     {"grid_columns", {"kp", "ki", "stable", "peak_time", "settling_time", "overshoot_pct", "phase_margin_deg"}},
                     {"grid", grid},
                     {"contours", contours}};
    std::cout << io::json_text(j, -1) << "\n";
    return;
  }
  auto yes = [](bool b) { return b ? "met" : "MISSED"; };
  fmt::print("MPRL design, {} loop ({}), grid {} x {} over kp [{:g}, {:g}], ki [{:g}, {:g}]\n", a.axis,
             describe(a.model, a.axis), a.grid, a.grid, o.kp_lo, o.kp_hi, o.ki_lo, o.ki_hi);
  fmt::print("gains        kp = {:.2f}, ki = {:.2f}  ({})\n", c.kp, c.ki,
             r.feasible ? fmt::format("the lowest gains that meet the specs with a {:.0f} % margin", 100.0 * std::min(o.min_slack, 0.5 * r.max_slack))
                        : std::string("no grid point meets all the specs: least violation"));
  fmt::print("peak time    {:.3f} s  (<= {:g} s: {})\n", c.peak_time, o.specs.max_peak_time_s, yes(v.peak_time));
  fmt::print("settling     {:.3f} s  (<= {:g} s, 2 % band: {})\n", c.settling_time, o.specs.max_settling_time_s, yes(v.settling_time));
  fmt::print("overshoot    {:.2f} %  (<= {:g} %: {})\n", c.overshoot, o.specs.max_overshoot_pct, yes(v.overshoot));
  const bool infinite_gm = o.specs.min_gain_margin_db >= control::infinite_margin_db;
  fmt::print("gain margin  {}  ({}: {})\n", std::isinf(c.gain_margin_db) ? std::string("inf") : fmt::format("{:.2f} dB", c.gain_margin_db),
             infinite_gm ? std::string("infinite") : fmt::format(">= {:g} dB", o.specs.min_gain_margin_db), yes(v.gain_margin));
  if (o.specs.min_phase_margin_deg > 0.0)
    fmt::print("phase margin {:.2f} deg  (>= {:g} deg: {})\n", c.phase_margin_deg, o.specs.min_phase_margin_deg, yes(v.required_phase_margin));
  else
    fmt::print("phase margin {:.2f} deg  (>= 60 deg on at least one axis; this axis: {})\n", c.phase_margin_deg,
               v.phase_margin ? "yes" : "no");
}

}  // namespace

void add_design(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* sub = app.add_subcommand("design", "Design PI gains by the multi-parameter root locus (Section 5)");
  sub->add_option("--method", args->method, "mprl")->default_val("mprl");
  CLI::Option* axis = sub->add_option("--axis", args->axis, "heave or yaw (default: the model's loop, else heave)")->default_val("heave");
  sub->add_flag("--force-axis", args->force_axis, "Use the model on --axis even when it models the other loop");
  sub->add_option("--model", args->model.model, "Built-in plant, or an identified model's JSON (default: paper:heave or paper:yaw)");
  sub->add_option("--num", args->model.num, "Plant numerator, descending powers of s");
  sub->add_option("--den", args->model.den, "Plant denominator, descending powers of s");
  sub->add_option("--kp-range", args->kp_range, "LO,HI of the kp grid");
  sub->add_option("--ki-range", args->ki_range, "LO,HI of the ki grid");
  sub->add_option("--grid", args->grid, "Grid points per gain")->default_val(60);
  sub->add_option("--specs", args->specs.file, "TOML of specs (max_peak_time_s, max_settling_time_s, max_overshoot_pct, min_gain_margin_db, min_phase_margin_deg)");
  sub->add_option("--tp", args->specs.tp, "Largest peak time, s (default: the axis's Section 5 value)");
  sub->add_option("--ts", args->specs.ts, "Largest settling time (2 % band), s");
  sub->add_option("--os", args->specs.os, "Largest overshoot, %");
  sub->add_option("--gm", args->specs.gm, "Smallest gain margin, dB (default inf, the paper's)");
  sub->add_option("--pm", args->specs.pm, "Smallest phase margin on this axis, deg (default none; the paper asks 60 on one axis)");
  sub->add_flag("--json", args->json, "Print one JSON object (with the grid and the spec contours)");
  sub->callback([args, axis] {
    args->axis_given = axis->count() > 0;
    run(*args);
  });
}

}  // namespace microrov::cli
