// report.md / report.html of `microrov reproduce`, with the figures of the paper redrawn from
// this run: every number comes from Results (the same values as results.json).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "microrov/control/specs.hpp"
#include "microrov/lti/frequency_response.hpp"
#include "microrov/lti/time_response.hpp"
#include "microrov/report/document.hpp"
#include "microrov/report/figure.hpp"
#include "microrov/report/table.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "reproduce_pipeline.hpp"

namespace microrov::cli {

namespace {

using report::Figure;
using report::Panel;
using report::Series;
using report::Table;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string num(double x, int digits = 3) {
  if (std::isinf(x)) return x > 0 ? "∞" : "-∞";
  if (std::isnan(x)) return "–";
  return fmt::format("{:.{}g}", x, digits);
}
std::string fixed(double x, int decimals) {
  if (std::isinf(x)) return x > 0 ? "∞" : "-∞";
  if (std::isnan(x)) return "–";
  return fmt::format("{:.{}f}", x, decimals);
}
std::string verdict(bool ok) { return ok ? "met" : "missed"; }
std::string pass(bool ok) { return ok ? "pass" : "fail"; }

Series line(std::string label, std::vector<double> x, std::vector<double> y, std::string style = "lines") {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = std::move(style);
  return s;
}

Figure start(const std::string& name, const std::string& title, const std::string& caption) {
  Figure f;
  f.name = name;
  f.title = title;
  f.caption = caption;
  return f;
}

// Every k-th sample, so that long records make light figures.
std::vector<double> thin(const std::vector<double>& v, std::size_t k) {
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += k) out.push_back(v[i]);
  return out;
}

Figure fit_figure(const std::string& name, const IdentifiedModel& m, bool validation, const std::string& caption) {
  Figure f = start(name, m.title + (validation ? ": cross-validation" : ": self-validation"), caption);
  Panel p;
  p.xlabel = "t (s)";
  p.ylabel = m.output + " (detrended)";
  const double fit = validation ? m.fit_valid : m.fit_train;
  p.series.push_back(line(validation ? "validation data" : "training data", validation ? m.t_valid : m.t_train,
                          validation ? m.y_valid : m.y_train));
  p.series.push_back(line(fmt::format("{} ({:.1f} % fit)", m.structure, fit), validation ? m.t_valid : m.t_train,
                          validation ? m.yhat_valid : m.yhat_train, "dashed"));
  f.panels.push_back(p);
  f.panel_height_px = 340;
  return f;
}

Figure resid_figure(const std::string& name, const IdentifiedModel& m, const std::string& caption) {
  Figure f = start(name, m.title + ": residual test (99 % band)", caption);
  std::vector<double> lags, pos;
  for (int k : m.resid.lags) lags.push_back(k);
  Panel a;
  a.title = "(a) autocorrelation of the residuals: " + pass(m.resid.acf_pass);
  a.xlabel = "lag (samples)";
  a.ylabel = "ACF";
  a.series.push_back(line("ACF", lags, m.resid.acf, "impulses"));
  a.hlines = {m.resid.acf_bound, -m.resid.acf_bound};
  Panel c;
  c.title = "(b) cross-correlation of residuals and input: " + pass(m.resid.ccf_pass);
  c.xlabel = "lag (samples)";
  c.ylabel = "CCF";
  c.series.push_back(line("CCF", lags, m.resid.ccf.front(), "impulses"));
  c.hlines = {m.resid.ccf_bound.front(), -m.resid.ccf_bound.front()};
  // Symmetric ranges that show the band as well as the largest correlation.
  auto span = [](const std::vector<double>& v, double bound) {
    double top = bound;
    for (double x : v) top = std::max(top, std::abs(x));
    return std::pair{-1.15 * top, 1.15 * top};
  };
  a.y_range = span(m.resid.acf, m.resid.acf_bound);
  c.y_range = span(m.resid.ccf.front(), m.resid.ccf_bound.front());
  f.panels = {a, c};
  return f;
}

Figure mprl_figure(const std::string& name, const AxisDesign& d, const std::string& caption) {
  Figure f = start(name, "MPRL contours, " + d.axis + " loop", caption);
  Panel p;
  p.xlabel = "kp";
  p.ylabel = "ki";
  p.x_range = std::pair{d.mprl.kp_values.front(), d.mprl.kp_values.back()};
  p.y_range = std::pair{d.mprl.ki_values.front(), d.mprl.ki_values.back()};
  for (const tune::Contour& c : d.mprl.contours) {
    Series s;
    const std::string q = c.quantity;
    s.label = (q == "peak_time" ? "Tp = " : q == "settling_time" ? "Ts = " : "%OS = ") + num(c.level) +
              (q == "overshoot" ? " %" : " s");
    for (const auto& pl : c.lines) {
      for (const auto& [x, y] : pl) {
        s.x.push_back(x);
        s.y.push_back(y);
      }
      s.x.push_back(nan);
      s.y.push_back(nan);
    }
    p.series.push_back(s);
  }
  for (const LoopRow& l : d.loops)
    p.series.push_back(line(fmt::format("{} ({:.0f}, {:.1f})", l.controller, l.kp, l.ki), {l.kp}, {l.ki}, "points"));
  f.panels.push_back(p);
  f.panel_height_px = 420;
  return f;
}

Figure step_figure(const std::string& name, const ModeResults& m, const std::string& caption) {
  Figure f = start(name, "Closed-loop unit steps on the " + m.mode + " models (Table 4)", caption);
  for (const AxisDesign* d : {&m.heave, &m.yaw}) {
    Panel p;
    p.title = d->axis;
    p.xlabel = "t (s)";
    p.ylabel = d->axis == "heave" ? "depth (per unit step)" : "yaw (per unit step)";
    lti::TimeOptions o;
    o.t_final = d->axis == "heave" ? 30.0 : 15.0;
    o.dt = 0.01;
    for (const LoopRow& l : d->loops) {
      const lti::TimeResponse r = lti::step(l.analysis.closed_loop, o);
      p.series.push_back(line(fmt::format("{} ({:.0f}, {:.1f})", l.controller, l.kp, l.ki), r.t, r.y,
                              l.controller.rfind("paper", 0) == 0 ? "dashed" : "lines"));
    }
    p.hlines = {0.98, 1.02};
    f.panels.push_back(p);
  }
  f.columns = 2;
  return f;
}

Figure bode_figure(const std::string& name, const AxisDesign& d, const std::string& caption) {
  Figure f = start(name, "Open-loop frequency response, " + d.axis + " (plant and loops)", caption);
  const std::vector<double> w = lti::logspace(-3, 2, 400);
  Panel mag, ph;
  mag.xlabel = ph.xlabel = "frequency (rad/s)";
  mag.ylabel = "magnitude (dB)";
  ph.ylabel = "phase (deg)";
  mag.log_x = ph.log_x = true;
  const lti::Bode pb = lti::bode(d.plant, w);
  mag.series.push_back(line("plant", pb.w, pb.magnitude_db, "dashed"));
  ph.series.push_back(line("plant", pb.w, pb.phase_deg, "dashed"));
  for (const LoopRow& l : d.loops) {
    const lti::Bode b = lti::bode(l.analysis.open_loop, w);
    const std::string label = fmt::format("{} PI: PM {:.1f} deg", l.controller, l.analysis.margins.phase_margin_deg);
    mag.series.push_back(line(label, b.w, b.magnitude_db));
    ph.series.push_back(line(label, b.w, b.phase_deg));
    if (l.analysis.margins.wcp) mag.vlines.push_back(*l.analysis.margins.wcp), ph.vlines.push_back(*l.analysis.margins.wcp);
  }
  mag.hlines = {0.0};
  ph.hlines = {-180.0};
  f.panels = {mag, ph};
  return f;
}

Figure convergence_figure(const std::string& name, const ModeResults& m, const std::string& caption) {
  Figure f = start(name, "Best ITAE against evaluations, " + m.mode + " models (mean over runs; MPA with its min-max band)",
                   caption);
  for (const AxisDesign* d : {&m.heave, &m.yaw}) {
    Panel p;
    p.title = d->axis;
    p.xlabel = "evaluations";
    p.ylabel = "best ITAE";
    p.log_x = p.log_y = true;
    for (const tune::CampaignResult& c : d->campaigns) {
      const std::size_t n = c.runs.front().convergence.size();
      Series s;
      s.label = c.settings.algorithm;
      s.style = c.settings.algorithm == "mpa" ? "lines" : "dashed";
      // About 120 log-spaced points.
      std::size_t last = 0;
      for (double e = 1.0; e <= static_cast<double>(n); e *= 1.06) {
        const std::size_t i = std::min(n, static_cast<std::size_t>(e)) - 1;
        if (i < last && !s.x.empty()) continue;
        last = i + 1;
        double sum = 0.0, lo = 1e300, hi = 0.0;
        for (const tune::RunResult& r : c.runs) {
          const double v = r.convergence[std::min(i, r.convergence.size() - 1)];
          sum += v;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        s.x.push_back(static_cast<double>(i + 1));
        s.y.push_back(sum / static_cast<double>(c.runs.size()));
        if (c.settings.algorithm == "mpa") {
          s.y_low.push_back(lo);
          s.y_high.push_back(hi);
        }
      }
      p.series.push_back(s);
    }
    f.panels.push_back(p);
  }
  f.columns = 2;
  return f;
}

Figure scenario_figure(const std::string& name, const Results& r, int scenario, const std::string& caption) {
  Figure f = start(name,
                   scenario == 1 ? "Scenario I: heave steps, yaw held at 0 (nonlinear vehicle)"
                                 : "Scenario II: yaw steps, depth held (nonlinear vehicle)",
                   caption);
  Panel depth, uh, yaw, uy;
  depth.title = "(a) depth";
  depth.ylabel = "depth (m)";
  uh.title = "(b) heave control effort";
  uh.ylabel = "u_heave (units)";
  yaw.title = "(c) yaw";
  yaw.ylabel = "yaw (rad)";
  uy.title = "(d) yaw control effort";
  uy.ylabel = "u_yaw (units)";
  for (Panel* p : {&depth, &uh, &yaw, &uy}) p->xlabel = "t (s)";
  const vehicle::Record* first = nullptr;
  for (const ScenarioRun& run : r.scenarios) {
    if (run.scenario != scenario) continue;
    const vehicle::Record& rec = run.record;
    if (!first) first = &rec;
    const std::vector<double> t = thin(rec.column("t"), 5);
    depth.series.push_back(line(run.label, t, thin(rec.column("depth_true_m"), 5)));
    uh.series.push_back(line(run.label, t, thin(rec.column("u_heave"), 5)));
    yaw.series.push_back(line(run.label, t, thin(rec.column("yaw_true_rad"), 5)));
    uy.series.push_back(line(run.label, t, thin(rec.column("u_yaw"), 5)));
  }
  // Setpoints last, so that each controller has the same colour in every panel.
  if (first) {
    const std::vector<double> t = thin(first->column("t"), 5);
    depth.series.push_back(line("setpoint", t, thin(first->column("depth_sp_m"), 5), "dashed"));
    yaw.series.push_back(line("setpoint", t, thin(first->column("yaw_sp_rad"), 5), "dashed"));
  }
  if (scenario == 1) f.panels = {depth, uh, yaw, uy};
  else f.panels = {yaw, uy, depth, uh};
  f.columns = 2;
  f.width_px = 1000;
  f.panel_height_px = 280;
  return f;
}

// The paper's printed Table 4 and 5 values (root locus, MPA).
struct Printed {
  double tp, ts, os, pm;
};
Printed printed(const std::string& axis, bool mpa) {
  if (axis == "heave") return mpa ? Printed{4.4, 11.2, 14.8, 71.4} : Printed{3.8, 10.5, 26.0, 68.5};
  return mpa ? Printed{1.18, 4.3, 18.0, 42.6} : Printed{3.0, 4.3, 22.0, 39.5};
}

const ModeResults* find_mode(const Results& r, const std::string& mode) {
  for (const ModeResults& m : r.modes)
    if (m.mode == mode) return &m;
  return nullptr;
}

const LoopRow* find_loop(const AxisDesign& d, const std::string& controller) {
  for (const LoopRow& l : d.loops)
    if (l.controller == controller) return &l;
  return nullptr;
}

// One quantity of a loop, with its verdict against the Section 5 specs.
struct Cell {
  std::string value, verdict;
};
Cell cell(const LoopRow* l, const std::string& q, const control::AxisSpecs& s) {
  if (!l) return {"–", "–"};
  const lti::LoopAnalysis& a = l->analysis;
  const bool ok = a.closed_loop_stable && a.step.status == lti::StepInfo::Status::ok;
  if (q == "gains") return {fmt::format("{:.0f}, {:.1f}", l->kp, l->ki), ""};
  if (q == "GM (dB)")
    return {num(a.margins.gain_margin_db), verdict(a.closed_loop_stable && a.margins.gain_margin_db >= 1e30)};
  if (q == "PM (deg)") return {fixed(a.margins.phase_margin_deg, 1), verdict(a.closed_loop_stable && a.margins.phase_margin_deg >= 60.0)};
  if (!ok) return {"unstable", "missed"};
  if (q == "Tp (s)") return {fixed(a.step.peak_time, 2), verdict(a.step.peak_time <= s.max_peak_time_s)};
  if (q == "Ts (s)") return {fixed(a.step.settling_time, 2), verdict(a.step.settling_time <= s.max_settling_time_s)};
  return {fixed(a.step.overshoot, 1), verdict(a.step.overshoot <= s.max_overshoot_pct)};
}

Table comparison_table(const Results& r, const std::string& axis, const std::vector<std::string>& quantities,
                       const std::string& caption) {
  const control::AxisSpecs& specs = axis == "heave" ? control::heave_specs : control::yaw_specs;
  const ModeResults* paper = find_mode(r, "paper");
  const ModeResults* ident = find_mode(r, "identified");
  auto axis_of = [&](const ModeResults* m) -> const AxisDesign* { return m ? (axis == "heave" ? &m->heave : &m->yaw) : nullptr; };
  Table t;
  t.caption = caption;
  t.header = {"quantity", "controller", "desired", "paper, printed", "paper model + paper gains", "",
              "paper model + our gains", "", "identified model + our gains", ""};
  t.align = "llrrrcrcrc";
  for (const std::string& q : quantities) {
    for (bool mpa : {false, true}) {
      const Printed pr = printed(axis, mpa);
      std::string desired, shown;
      if (q == "gains") {
        desired = "";
        const auto g = axis == "heave" ? (mpa ? vehicle::paper_heave_mpa : vehicle::paper_heave_mprl)
                                       : (mpa ? vehicle::paper_yaw_mpa : vehicle::paper_yaw_mprl);
        shown = fmt::format("{:.0f}, {:.0f}", g.kp, g.ki);
      } else if (q == "Tp (s)") {
        desired = fmt::format("≤ {:g}", specs.max_peak_time_s);
        shown = num(pr.tp);
      } else if (q == "Ts (s)") {
        desired = fmt::format("≤ {:g}", specs.max_settling_time_s);
        shown = num(pr.ts);
      } else if (q == "%OS") {
        desired = fmt::format("≤ {:g}", specs.max_overshoot_pct);
        shown = num(pr.os);
      } else if (q == "GM (dB)") {
        desired = "∞";
        shown = "∞";
      } else {
        desired = "≥ 60 (one axis)";
        shown = num(pr.pm);
      }
      const Cell a = cell(axis_of(paper) ? find_loop(*axis_of(paper), mpa ? "paper MPA" : "paper MPRL") : nullptr, q, specs);
      const Cell b = cell(axis_of(paper) ? find_loop(*axis_of(paper), mpa ? "MPA" : "MPRL") : nullptr, q, specs);
      const Cell c = cell(axis_of(ident) ? find_loop(*axis_of(ident), mpa ? "MPA" : "MPRL") : nullptr, q, specs);
      t.rows.push_back({q, mpa ? "MPA" : "root locus (MPRL)", desired, shown, a.value, a.verdict, b.value, b.verdict, c.value,
                        c.verdict});
    }
  }
  return t;
}

std::string poles_text(const lti::TransferFunction& g) {
  std::string s;
  for (const auto& p : lti::poles(g)) {
    if (!s.empty()) s += ", ";
    s += std::abs(p.imag()) < 1e-12 ? fmt::format("{:.3g}", p.real()) : fmt::format("{:.3g}{:+.3g}j", p.real(), p.imag());
  }
  return s;
}

}  // namespace

void write_report(const Results& r, const nlohmann::json& j) {
  namespace fs = std::filesystem;
  const std::string out = r.settings.out, figdir = (fs::path(out) / "figures").string();
  const ReproduceSettings& s = r.settings;
  std::vector<Figure> figs;
  std::vector<std::pair<std::string, std::string>> placed;  // (figure name, section) in order
  const IdentifiedModel* tf = find_identified(r, "coupling_tf");
  const IdentifiedModel* ax = find_identified(r, "coupling_armax");
  const IdentifiedModel* hv = find_identified(r, "heave");
  const IdentifiedModel* yw = find_identified(r, "yaw");
  const ModeResults& pm = r.modes.front();

  if (tf) {
    figs.push_back(fit_figure("fig07_tf_fit", *tf, false, "Coupling TF model against its training data (as the paper's Fig 7)."));
    figs.push_back(resid_figure("fig08_tf_resid", *tf, "Residual test of the TF model (Fig 8): the ACF leaves the 99 % band, the CCF stays inside."));
    figs.push_back(fit_figure("fig10_armax_fit", *ax, false, "ARMAX model against its training data (Fig 10)."));
    figs.push_back(resid_figure("fig11_armax_resid", *ax, "Residual test of the ARMAX model (Fig 11)."));
    figs.push_back(fit_figure("fig13_armax_validation", *ax, true, "ARMAX model against a distinct validation experiment (Fig 13)."));
    Figure siso = start("fig_siso_validation", "The SISO models for design, on the validation experiments (eqs 29-30 analogues)",
                        "Heave (depth / vertical thrust) and yaw (heading / differential thrust) models on validation data.");
    for (const IdentifiedModel* m : {hv, yw}) {
      Panel p;
      p.title = fmt::format("{}: {} ({:.1f} % fit)", m->key, m->structure, m->fit_valid);
      p.xlabel = "t (s)";
      p.ylabel = m->output + " (detrended)";
      p.series.push_back(line("validation data", m->t_valid, m->y_valid));
      p.series.push_back(line("model", m->t_valid, m->yhat_valid, "dashed"));
      siso.panels.push_back(p);
    }
    siso.columns = 2;
    figs.push_back(siso);
  }
  figs.push_back(mprl_figure("fig15_mprl_heave", pm.heave, "MPRL contours of the heave loop at the Section 5 limits, with the chosen gains (Fig 15)."));
  figs.push_back(mprl_figure("fig16_mprl_yaw", pm.yaw, "MPRL contours of the yaw loop (Fig 16)."));
  for (const ModeResults& m : r.modes)
    figs.push_back(step_figure("fig_steps_" + m.mode, m, "Unit-step responses of the closed loops on the " + m.mode +
                                                            " models, with the 2 % settling band (Table 4)."));
  figs.push_back(bode_figure("fig18_bode_heave", pm.heave, "Bode plot of the heave plant and loops; dashed verticals at the gain crossovers (Fig 18)."));
  figs.push_back(bode_figure("fig19_bode_yaw", pm.yaw, "Bode plot of the yaw plant and loops (Fig 19)."));
  figs.push_back(convergence_figure("fig_convergence", pm, "Convergence of MPA and its pagmo peers at equal budgets (2 N T evaluations per run)."));
  figs.push_back(scenario_figure("fig20_scenario1", r, 1, "Scenario I on the nonlinear coupled vehicle (Fig 20), with the feed-forward run."));
  figs.push_back(scenario_figure("fig21_scenario2", r, 2, "Scenario II on the nonlinear coupled vehicle (Fig 21)."));

  std::map<std::string, report::FigureFiles> files;
  std::vector<report::FigureFiles> list;
  if (s.figures) {
    for (const Figure& f : figs) {
      list.push_back(report::write_figure(f, figdir));
      files[f.name] = list.back();
    }
    report::render(list, figdir);
  }
  auto figure = [&](report::Document& d, const std::string& name) {
    if (!s.figures) return;
    for (const Figure& f : figs)
      if (f.name == name) d.figure(files.at(name), f.caption);
  };

  report::Document doc("microrov reproduce: the MicroROV workflow end to end");
  doc.paragraph(fmt::format(
      "Data, models, controllers and verification of the paper's compact ROV, redone by microrov on its simulated vehicle "
      "(seed {}, models: {}). Every number here is in `results.json`; each figure has its data (`.dat`) and gnuplot "
      "script (`.gp`) in `figures/`. Conventions: fit is MATLAB's NRMSE fit in percent, residual bands at 99 %, "
      "settling within 2 %, margins as MATLAB's `margin`.",
      s.seed, s.models));

  // Summary.
  doc.heading(2, "Summary");
  {
    Table t;
    t.caption = "Key results";
    t.header = {"result", "value"};
    t.align = "ll";
    if (tf) {
      t.rows.push_back({"coupling TF model " + tf->structure, fmt::format("fit {:.1f} % (validation {:.1f} %), ACF {}, CCF {}",
                                                                         tf->fit_train, tf->fit_valid, pass(tf->resid.acf_pass),
                                                                         pass(tf->resid.ccf_pass))});
      t.rows.push_back({"coupling ARMAX model " + ax->structure, fmt::format("fit {:.1f} % (validation {:.1f} %), ACF {}, CCF {}",
                                                                            ax->fit_train, ax->fit_valid, pass(ax->resid.acf_pass),
                                                                            pass(ax->resid.ccf_pass))});
    }
    for (const ModeResults& m : r.modes)
      for (const AxisDesign* d : {&m.heave, &m.yaw}) {
        const LoopRow& rl = d->loops[0];
        const LoopRow& mp = d->loops[1];
        t.rows.push_back({m.mode + " " + d->axis + " gains (kp, ki)",
                          fmt::format("MPRL {:.0f}, {:.1f}; MPA {:.1f}, {:.1f} (ITAE {:.4g})", rl.kp, rl.ki, mp.kp, mp.ki,
                                      d->campaigns.front().best.cost)});
      }
    for (const ScenarioRun& run : r.scenarios)
      if (run.scenario == 1)
        t.rows.push_back({"Scenario I, " + run.label, fmt::format("yaw deviation peak {:.3f} rad, RMS {:.4f} rad; depth RMS error {:.3f} m",
                                                                 run.metrics.yaw_rad.peak, run.metrics.yaw_rad.rms, run.metrics.depth_m.rms)});
    if (j.contains("feed_forward"))
      t.rows.push_back({"heave -> yaw feed-forward", fmt::format("gain {:.4f}: yaw peak -{:.0f} %, RMS -{:.0f} %",
                                                                 r.feed_forward, j["feed_forward"]["yaw_peak_rad"]["reduction_pct"].get<double>(),
                                                                 j["feed_forward"]["yaw_rms_rad"]["reduction_pct"].get<double>())});
    doc.table(t);
  }

  if (tf) {
    doc.heading(2, "1. Virtual pool");
    doc.paragraph(fmt::format(
        "Four open-loop multistep experiments on the nonlinear simulator (150 s each at 50 Hz, steps on a 0.1 s grid): heave "
        "(40 units around the trim thrust at 1 m) and yaw (20 units of differential thrust), each once for training (seed {}) "
        "and once for validation (seed {}, another step pattern and sensor noise). The telemetry is in `data/` with the "
        "columns `microrov identify` reads.",
        s.seed, s.seed + 1));
    doc.heading(2, "2. Identification");
    doc.paragraph(fmt::format(
        "The 50 Hz records are down-sampled to {:g} s (the inputs are held on that grid, so nothing is lost) and detrended. "
        "The TF model has the structure the data support (two poles, one zero; see docs/paper-notes.md for the paper's "
        "three-pole eq 17); the ARMAX orders are the smallest whose residuals pass both tests. The paper's ARMAX orders "
        "[3 2 2 1] are shown too.",
        0.02 * static_cast<double>(s.decimate)));
    Table t;
    t.caption = "Identified models (fit on training / validation data; residual tests on training data, 99 %)";
    t.header = {"model", "structure", "fit %", "validation fit %", "ACF", "CCF", "continuous poles"};
    t.align = "llrrccl";
    for (const IdentifiedModel& m : r.identified)
      t.rows.push_back({m.key, m.structure, fixed(m.fit_train, 1), fixed(m.fit_valid, 1), pass(m.resid.acf_pass),
                        pass(m.resid.ccf_pass), poles_text(m.continuous)});
    doc.table(t);
    doc.paragraph("As in the paper, the TF model's residuals are not white (its ACF leaves the band: the noise and the "
                  "coupled dynamics are not modelled) while they are uncorrelated with the input; the ARMAX model's noise "
                  "model whitens them.");
    for (const char* n : {"fig07_tf_fit", "fig08_tf_resid", "fig10_armax_fit", "fig11_armax_resid", "fig13_armax_validation",
                          "fig_siso_validation"})
      figure(doc, n);
  }

  doc.heading(2, "3. Design: MPRL and MPA");
  {
    doc.paragraph(fmt::format(
        "MPRL: closed-loop step characteristics over a {0}×{0} grid of (kp, ki); the gains that meet Tp, Ts and %OS with the "
        "most slack. MPA: {1} agents, {2} iterations, {3} seeded runs, ITAE of the unit step over {4:g} s on the digital loop "
        "(Table 3 bounds: heave [20, 400], yaw [50, 300]); the pagmo peers run at the same budget of {5} evaluations per run.",
        s.mprl_steps, s.agents, s.iterations, s.runs, s.horizon_s, 2ull * s.agents * s.iterations));
    {
      Table t;
      t.caption = "MPRL choices (slack: the least relative margin to Tp, Ts and %OS; negative = a spec missed)";
      t.header = {"models", "axis", "kp", "ki", "slack", "feasible grid point", "choice"};
      t.align = "llrrrcl";
      for (const ModeResults& m : r.modes)
        for (const AxisDesign* d : {&m.heave, &m.yaw})
          t.rows.push_back({m.mode, d->axis, fixed(d->mprl.choice.kp, 1), fixed(d->mprl.choice.ki, 1), fixed(d->mprl.choice.slack, 3),
                            d->mprl.feasible ? "yes" : "no",
                            d->mprl.feasible ? "lowest gains with the required margin" : "least violation"});
      doc.table(t);
    }
    for (const ModeResults& m : r.modes) {
      Table t;
      t.caption = "Campaigns on the " + m.mode + " models (best of the runs; statistics of the runs' final ITAE)";
      t.header = {"axis", "algorithm", "kp", "ki", "best ITAE", "mean", "std", "worst", "on bound"};
      t.align = "llrrrrrrc";
      for (const AxisDesign* d : {&m.heave, &m.yaw})
        for (const tune::CampaignResult& c : d->campaigns)
          t.rows.push_back({d->axis, c.settings.algorithm, fixed(c.best.kp, 1), fixed(c.best.ki, 1), num(c.best.cost, 6),
                            num(c.mean, 6), num(c.std, 2), num(c.worst, 6), c.best_on_bound ? "yes" : "no"});
      doc.table(t);
    }
    figure(doc, "fig15_mprl_heave");
    figure(doc, "fig16_mprl_yaw");
    figure(doc, "fig_convergence");
  }

  doc.heading(2, "4. Analysis: Tables 4 and 5");
  doc.paragraph("Each computed column has its verdict against Section 5 (Tp, Ts 2 %, %OS; infinite gain margin; phase "
                "margin ≥ 60° in at least one axis — the per-axis verdict below says whether this axis has it). "
                "\"Paper model + paper gains\" recomputes the paper's own numbers; docs/paper-notes.md explains every "
                "difference larger than rounding.");
  for (const char* axis : {"heave", "yaw"}) {
    doc.table(comparison_table(r, axis, {"gains", "Tp (s)", "Ts (s)", "%OS"}, std::string("Table 4, ") + axis + ": time domain"));
    doc.table(comparison_table(r, axis, {"GM (dB)", "PM (deg)"}, std::string("Table 5, ") + axis + ": frequency domain"));
  }
  {
    std::vector<std::string> items;
    for (const auto& [mode, rule] : j["design"].items())
      for (const auto& [ctrl, ok] : rule["phase_margin_rule"].items())
        items.push_back(fmt::format("{} models, {}: phase margin ≥ 60° in at least one axis — {}", mode, ctrl,
                                    ok.get<bool>() ? "met" : "missed"));
    doc.bullets(items);
  }
  for (const ModeResults& m : r.modes) figure(doc, "fig_steps_" + m.mode);
  figure(doc, "fig18_bode_heave");
  figure(doc, "fig19_bode_yaw");

  doc.heading(2, "5. Verification: Scenarios I and II");
  {
    doc.paragraph(fmt::format("The {} models' gains on the nonlinear coupled vehicle (thruster dead band, saturation and lag, "
                              "tether, sensor noise; seed {}). Errors use the true state.",
                              r.primary, s.seed));
    Table t;
    t.caption = "Scenario metrics (RMS and peak over the run; effort as the command's deviation from trim)";
    t.header = {"scenario", "controller", "depth RMS (m)", "depth peak (m)", "yaw RMS (rad)", "yaw peak (rad)",
                "u_heave RMS", "u_yaw RMS", "saturated (s)"};
    t.align = "llrrrrrrr";
    for (const ScenarioRun& run : r.scenarios) {
      const vehicle::ScenarioMetrics& m = run.metrics;
      t.rows.push_back({run.scenario == 1 ? "I" : "II", run.label, fixed(m.depth_m.rms, 3), fixed(m.depth_m.peak, 3),
                        fixed(m.yaw_rad.rms, 4), fixed(m.yaw_rad.peak, 3), fixed(m.u_heave.rms, 1), fixed(m.u_yaw.rms, 1),
                        fixed(m.saturated_s, 2)});
    }
    doc.table(t);
    figure(doc, "fig20_scenario1");
    figure(doc, "fig21_scenario2");
  }

  doc.heading(2, "6. Beyond the paper: heave -> yaw feed-forward");
  if (j.contains("feed_forward")) {
    const auto& ff = j["feed_forward"];
    doc.paragraph(fmt::format(
        "The paper counters the coupling with the yaw loop alone. Adding u_yaw += k u_heave with k = {:.4f} ({}) cancels "
        "the vertical thruster's steady reaction torque before the heading error shows it. Scenario I with the MPA gains: "
        "yaw peak {:.3f} -> {:.3f} rad (-{:.0f} %), RMS {:.4f} -> {:.4f} rad (-{:.0f} %). A static gain cannot cancel the "
        "thruster lag and the rotor's spin-up reaction, which is what remains.",
        r.feed_forward, r.feed_forward_source, ff["yaw_peak_rad"]["without"].get<double>(), ff["yaw_peak_rad"]["with"].get<double>(),
        ff["yaw_peak_rad"]["reduction_pct"].get<double>(), ff["yaw_rms_rad"]["without"].get<double>(),
        ff["yaw_rms_rad"]["with"].get<double>(), ff["yaw_rms_rad"]["reduction_pct"].get<double>()));
  }

  doc.heading(2, "Run");
  doc.code(fmt::format("microrov reproduce --out {} --models {} --seed {} --runs {} --agents {} --iterations {}", s.out, s.models,
                       s.seed, s.runs, s.agents, s.iterations));
  {
    std::vector<std::string> items;
    for (const auto& [stage, secs] : r.timings_s) items.push_back(fmt::format("{}: {:.2f} s", stage, secs));
    doc.bullets(items);
  }
  report::write_report(doc, out);
}

}  // namespace microrov::cli
