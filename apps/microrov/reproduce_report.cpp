// report.md / report.html of `microrov reproduce`, with the figures of the paper redrawn from
// this run: every number comes from Results (the same values as results.json).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <limits>
#include <numbers>

#include "microrov/control/specs.hpp"
#include "microrov/lti/frequency_response.hpp"
#include "microrov/lti/hinf_norm.hpp"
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
  // The PI acts on the error in m (heave) or rad (yaw) and commands thrust in command units.
  const std::string e = d.axis == "heave" ? "m" : "rad";
  p.xlabel = "kp (command units / " + e + ")";
  p.ylabel = "ki (command units / (" + e + " s))";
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
  // Which side of each contour is feasible: the grid points that meet Tp, Ts and %OS at once.
  Series ok;
  ok.label = "meets Tp, Ts and %OS";
  ok.style = "dots";
  for (const tune::GridPoint& g : d.mprl.grid)
    if (g.slack >= 0.0) ok.x.push_back(g.kp), ok.y.push_back(g.ki);
  if (!ok.x.empty()) p.series.insert(p.series.begin(), ok);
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

// A panel of signals against time.
Panel time_panel(const std::string& title, const std::string& ylabel) {
  Panel p;
  p.title = title;
  p.ylabel = ylabel;
  p.xlabel = "t (s)";
  return p;
}

// The open-loop multistep experiments (the paper's Fig 5): each axis's input and response, the
// training record solid, the validation record (another seed and step pattern) dashed.
Figure experiments_figure(const std::string& name, const Results& r, const std::string& caption) {
  Figure f = start(name, "Open-loop multistep experiments in the virtual pool (Fig 5)", caption);
  Panel uh = time_panel("(a) heave input", "u_heave (command units)"), depth = time_panel("(b) depth response", "depth (m)");
  Panel uy = time_panel("(c) yaw input", "u_yaw (command units)"), yaw = time_panel("(d) yaw response", "yaw (rad)");
  for (const char* part : {"train", "valid"}) {
    const std::string style = std::string(part) == "train" ? "lines" : "dashed";
    const std::string label = std::string(part) == "train" ? "training" : "validation";
    if (const auto it = r.experiments.find(std::string("heave_") + part); it != r.experiments.end()) {
      const std::vector<double> t = thin(it->second.column("t"), 5);
      uh.series.push_back(line(label, t, thin(it->second.column("u_heave"), 5), style == "lines" ? "steps" : style));
      depth.series.push_back(line(label, t, thin(it->second.column("depth_m"), 5), style));
    }
    if (const auto it = r.experiments.find(std::string("yaw_") + part); it != r.experiments.end()) {
      const std::vector<double> t = thin(it->second.column("t"), 5);
      uy.series.push_back(line(label, t, thin(it->second.column("u_yaw"), 5), style == "lines" ? "steps" : style));
      yaw.series.push_back(line(label, t, thin(it->second.column("yaw_rad"), 5), style));
    }
  }
  f.panels = {uh, depth, uy, yaw};
  f.columns = 2;
  f.width_px = 1000;
  f.panel_height_px = 260;
  return f;
}

Figure scenario_figure(const std::string& name, const Results& r, int scenario, const std::string& caption) {
  Figure f = start(name,
                   scenario == 1 ? "Scenario I: heave steps, yaw held at 0 (nonlinear vehicle)"
                                 : "Scenario II: yaw steps, depth held (nonlinear vehicle)",
                   caption);
  Panel depth = time_panel("(a) depth", "depth (m)"), uh = time_panel("(b) heave control effort", "u_heave (command units)");
  Panel yaw = time_panel("(c) yaw", "yaw (rad)"), uy = time_panel("(d) yaw control effort", "u_yaw (command units)");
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
  if (scenario == 1) {
    f.panels = {depth, uh, yaw, uy};
  } else {  // the commanded axis first, lettered in reading order
    yaw.title = "(a) yaw";
    uy.title = "(b) yaw control effort";
    depth.title = "(c) depth";
    uh.title = "(d) heave control effort";
    f.panels = {yaw, uy, depth, uh};
  }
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
  if (q == "GM (dB)") {
    const bool met = a.closed_loop_stable && a.margins.gain_margin_db >= control::infinite_margin_db;
    // Section 5 asks for an infinite gain margin: a finite one, however large, is short of it.
    return {num(a.margins.gain_margin_db), met ? "met" : a.closed_loop_stable ? "missed (spec: infinite)" : "missed"};
  }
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


// Section 7: robustness of the coupled loop.

double db(double gain) { return 20.0 * std::log10(gain); }

std::vector<const RobustnessRow*> robustness_rows(const Results& r, const std::string& mode) {
  std::vector<const RobustnessRow*> rows;
  for (const RobustnessRow& row : r.robustness)
    if (row.mode == mode) rows.push_back(&row);
  return rows;
}

const RobustnessRow* find_row(const Results& r, const std::string& mode, const std::string& controller) {
  for (const RobustnessRow& row : r.robustness)
    if (row.mode == mode && row.controller == controller) return &row;
  return nullptr;
}

std::string controller_text(const RobustnessRow& row) {
  return row.heave_to_yaw_ff != 0.0 ? fmt::format("{} (ff {:.4f})", row.controller, row.heave_to_yaw_ff) : row.controller;
}

std::string classical_text(const lti::Margins& m) {
  return fmt::format("{} dB / {}°", num(m.gain_margin_db), fixed(m.phase_margin_deg, 1));
}

// alpha, then the disk's gain (balanced: symmetric in dB) and phase variations.
std::string disk_text(const lti::DiskMargin& m) {
  if (!(m.alpha > 0.0)) return "0 (unstable)";
  return fmt::format("{}; ±{} dB; ±{}°", fixed(m.alpha, 3), fixed(m.gain_margin_high_db(), 2), fixed(m.phase_margin_deg, 1));
}

// The channel whose loop-at-a-time margin is the least.
std::string worst_channel_text(const std::vector<lti::DiskMargin>& v, const std::vector<std::string>& names) {
  if (v.empty()) return "–";
  std::size_t k = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i].alpha < v[k].alpha) k = i;
  return fmt::format("{} ({})", fixed(v[k].alpha, 3), k < names.size() ? names[k] : std::to_string(k));
}

std::string peak_text(const lti::PeakGain& p) {
  return fmt::format("{} ({} dB)", fixed(p.value, 3), std::isfinite(p.value) ? fixed(db(p.value), 2) : num(p.value));
}

Table robustness_table(const Results& r, const std::string& mode) {
  Table t;
  t.caption = "Robustness, " + mode + " models (coupling: " + robustness_rows(r, mode).front()->coupling +
              "). Disk margins: alpha; the gain (dB) and phase (deg) variations the disk covers simultaneously.";
  t.header = {"controller",       "classical GM / PM, heave", "classical GM / PM, yaw",     "disk, heave loop alone",
              "disk, yaw loop alone", "loop-at-a-time input / output (worst channel)", "multiloop, input",
              "multiloop, output", "Ms", "Mt"};
  t.align = "llllllllrr";
  for (const RobustnessRow* row : robustness_rows(r, mode)) {
    const lti::LoopRobustness& c = row->coupled;
    t.rows.push_back({controller_text(*row), classical_text(row->heave_loop.classical), classical_text(row->yaw_loop.classical),
                      disk_text(row->heave_loop.disk), disk_text(row->yaw_loop.disk),
                      worst_channel_text(c.input_loop_at_a_time, {"u_heave", "u_yaw"}) + " / " +
                          worst_channel_text(c.output_loop_at_a_time, {"z", "psi"}),
                      disk_text(c.input_multiloop.margin) + (c.input_multiloop.certified ? "" : " (grid)"),
                      disk_text(c.output_multiloop.margin) + (c.output_multiloop.certified ? "" : " (grid)"),
                      peak_text(c.sensitivity_peak), peak_text(c.complementary_peak)});
  }
  return t;
}

// Where the coupling shows: the entries of S_o against its largest singular value.
Table sensitivity_table(const Results& r) {
  Table t;
  t.caption = "Output sensitivity S_o = (I + P K)^-1 of the coupled loop, entry by entry (peaks over frequency): the "
              "diagonal entries are the SISO loops' sensitivities, the off-diagonal entry is the heading error per "
              "unit depth command (rad/m)";
  t.header = {"models", "controller", "|S_o(z, z)| = |S_heave|", "|S_o(psi, psi)| = |S_yaw|", "|S_o(psi, z)|",
              "Ms = max sigma(S_o)", "Mt", "max sigma(K S_o)"};
  t.align = "llrrrrrr";
  for (const RobustnessRow& row : r.robustness) {
    if (row.sensitivity_entries.size() != 2) continue;
    const auto& e = row.sensitivity_entries;
    t.rows.push_back({row.mode, controller_text(row), fixed(e[0][0].value, 3), fixed(e[1][1].value, 3), fixed(e[1][0].value, 3),
                      fixed(row.coupled.sensitivity_peak.value, 3), fixed(row.coupled.complementary_peak.value, 3),
                      num(row.coupled.control_peak.value, 4)});
  }
  return t;
}

// A log grid a decade either side of the closed-loop poles' magnitudes.
std::vector<double> pole_grid(const std::vector<const RobustnessRow*>& rows) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const RobustnessRow* row : rows)
    for (const std::complex<double>& p : row->coupled.poles)
      if (std::abs(p) > 1e-9) lo = std::min(lo, std::abs(p)), hi = std::max(hi, std::abs(p));
  if (!(hi > 0.0)) lo = 1e-2, hi = 1e2;
  return lti::logspace(std::floor(std::log10(lo)) - 1.0, std::ceil(std::log10(hi)) + 1.0, 500);
}

Figure sigma_figure(const std::string& name, const std::vector<const RobustnessRow*>& rows, const std::string& caption) {
  Figure f = start(name, "Largest singular value of the output sensitivity and complementary sensitivity, " +
                             rows.front()->mode + " models",
                   caption);
  const std::vector<double> w = pole_grid(rows);
  Panel ps, pt;
  ps.title = "(a) sigma_max(S_o)";
  pt.title = "(b) sigma_max(T_o)";
  ps.xlabel = pt.xlabel = "frequency (rad/s)";
  ps.ylabel = "sigma_max(S_o) (dB)";
  pt.ylabel = "sigma_max(T_o) (dB)";
  ps.log_x = pt.log_x = true;
  Series ms = line("computed peaks (Ms)", {}, {}, "points"), mt = line("computed peaks (Mt)", {}, {}, "points");
  auto mark = [&](Series& s, const lti::PeakGain& p) {
    if (!std::isfinite(p.value)) return;
    s.x.push_back(std::clamp(std::isnan(p.frequency) ? w.front() : p.frequency, w.front(), w.back()));
    s.y.push_back(db(p.value));
  };
  for (const RobustnessRow* row : rows) {
    if (!row->loop || !row->loop->stable) continue;
    const std::vector<Eigen::VectorXd> ss = lti::sigma(row->loop->output_sensitivity, w);
    const std::vector<Eigen::VectorXd> st = lti::sigma(row->loop->complementary, w);
    std::vector<double> ys, yt;
    for (std::size_t i = 0; i < w.size(); ++i) {
      ys.push_back(db(std::max(ss[i](0), 1e-300)));
      yt.push_back(db(std::max(st[i](0), 1e-300)));
    }
    const std::string style = row->heave_to_yaw_ff != 0.0 ? "dashed" : "lines";
    ps.series.push_back(line(fmt::format("{}: Ms {:.3f}", row->controller, row->coupled.sensitivity_peak.value), w, ys, style));
    pt.series.push_back(line(fmt::format("{}: Mt {:.3f}", row->controller, row->coupled.complementary_peak.value), w, yt, style));
    mark(ms, row->coupled.sensitivity_peak);
    mark(mt, row->coupled.complementary_peak);
  }
  ps.series.push_back(ms);
  pt.series.push_back(mt);
  ps.hlines = pt.hlines = {0.0};
  // Below -40 dB the curves only say that the integrators act; room above the peaks for the key.
  for (Panel* p : {&ps, &pt}) {
    double top = 0.0;
    for (const Series& s : p->series)
      for (double y : s.y) top = std::max(top, y);
    p->y_range = std::pair{-40.0, std::ceil(top / 5.0) * 5.0 + 20.0};
  }
  f.panels = {ps, pt};
  f.columns = 2;
  f.width_px = 1000;
  f.panel_height_px = 340;
  return f;
}

// The boundary of the balanced disk D(alpha, 0) = {(1 + d / 2) / (1 - d / 2) : |d| <= alpha} as
// (gain variation dB, phase variation deg).
Series disk_region(const std::string& label, double alpha, const std::string& style) {
  Series s = line(label, {}, {}, style);
  if (!(alpha > 0.0) || alpha >= 2.0) return s;  // empty, or unbounded (contains infinite gain)
  for (int k = 0; k <= 720; ++k) {
    const std::complex<double> d = std::polar(alpha, 2.0 * std::numbers::pi * k / 720.0);
    const std::complex<double> f = (1.0 + d / 2.0) / (1.0 - d / 2.0);
    s.x.push_back(db(std::abs(f)));
    s.y.push_back(std::arg(f) * 180.0 / std::numbers::pi);
  }
  return s;
}

Figure disk_figure(const std::string& name, const RobustnessRow& row, const std::string& caption) {
  Figure f = start(name, "Simultaneous gain and phase variations tolerated, " + row.controller + " on the " + row.mode + " models",
                   caption);
  Panel p;
  p.xlabel = "gain variation (dB)";
  p.ylabel = "phase variation (deg)";
  const lti::MultiloopMargin& ml = row.coupled.output_multiloop;
  p.series.push_back(disk_region(fmt::format("heave loop alone: alpha {:.3f}", row.heave_loop.disk.alpha), row.heave_loop.disk.alpha, "lines"));
  p.series.push_back(disk_region(fmt::format("yaw loop alone: alpha {:.3f}", row.yaw_loop.disk.alpha), row.yaw_loop.disk.alpha, "lines"));
  p.series.push_back(disk_region(fmt::format("multiloop (both channels at once): alpha {:.3f}", ml.margin.alpha), ml.margin.alpha,
                                 "dashed"));
  // The classical margins: phase alone at 0 dB (the gain margins are infinite, off the plot when so).
  Series pm = line("classical phase margins (heave, yaw)", {}, {}, "points");
  for (const AxisRobustness* a : {&row.heave_loop, &row.yaw_loop})
    if (std::isfinite(a->classical.phase_margin_deg)) {
      pm.x.insert(pm.x.end(), {0.0, 0.0});
      pm.y.insert(pm.y.end(), {a->classical.phase_margin_deg, -a->classical.phase_margin_deg});
    }
  p.series.push_back(pm);
  // Room above the regions for the key.
  double top = 1.0;
  for (const Series& s : p.series)
    for (double y : s.y) top = std::max(top, std::abs(y));
  p.y_range = std::pair{-1.1 * top, 1.9 * top};
  p.hlines = {0.0};
  p.vlines = {0.0};
  f.panels = {p};
  f.panel_height_px = 440;
  return f;
}

// The paragraph on the paper's "robust" claim, from the numbers: the facts are checked on every row
// and any that fails is said.
std::string robustness_paragraph(const Results& r) {
  double worst_multi = 0.0, worst_lat = 0.0;
  int classical_inf = 0, disk_pm_above = 0, rows = 0, loops = 0;
  double disk_db_lo = std::numeric_limits<double>::infinity(), disk_db_hi = 0.0, pm_gap = -1.0;
  std::string pm_gap_text;
  for (const RobustnessRow& row : r.robustness) {
    ++rows;
    const double m = std::min(row.heave_loop.disk.alpha, row.yaw_loop.disk.alpha);
    worst_multi = std::max({worst_multi, std::abs(row.coupled.input_multiloop.margin.alpha - m),
                            std::abs(row.coupled.output_multiloop.margin.alpha - m)});
    const double siso[2] = {row.heave_loop.disk.alpha, row.yaw_loop.disk.alpha};
    for (std::size_t k = 0; k < 2 && k < row.coupled.input_loop_at_a_time.size(); ++k)
      worst_lat = std::max({worst_lat, std::abs(row.coupled.input_loop_at_a_time[k].alpha - siso[k]),
                            std::abs(row.coupled.output_loop_at_a_time[k].alpha - siso[k])});
    if (row.heave_to_yaw_ff != 0.0) continue;  // its loops are MPA's
    for (const AxisRobustness* a : {&row.heave_loop, &row.yaw_loop}) {
      ++loops;
      classical_inf += std::isinf(a->classical.gain_margin_db) ? 1 : 0;
      disk_pm_above += a->disk.phase_margin_deg > a->classical.phase_margin_deg + 1e-9 ? 1 : 0;
      if (std::isinf(a->classical.gain_margin_db)) {
        disk_db_lo = std::min(disk_db_lo, a->disk.gain_margin_high_db());
        disk_db_hi = std::max(disk_db_hi, a->disk.gain_margin_high_db());
      }
      const double gap = a->classical.phase_margin_deg - a->disk.phase_margin_deg;
      if (gap > pm_gap) pm_gap = gap, pm_gap_text = fmt::format("{} {} loop with {}: ±{:.1f}° against {:.1f}°", row.mode,
                                                                  a == &row.heave_loop ? "heave" : "yaw", row.controller,
                                                                  a->disk.phase_margin_deg, a->classical.phase_margin_deg);
    }
  }
  std::string text = fmt::format(
      "**What \"robust\" amounts to.** The paper gauges robustness by each loop's gain and phase margins alone. Both the "
      "plant [z/u_h, 0; ψ/u_h, ψ/u_y] and the controller (diagonal PI, u_yaw += ff u_heave) are lower triangular, so "
      "det(I + L) is the product of the two SISO loops' return differences and the coupling enters neither loop. "
      "The numbers bear this out on all {} rows: ",
      rows);
  text += worst_multi < 1e-6
              ? fmt::format("the multiloop disk margin, at the plant input and output, equals the smaller SISO disk margin "
                            "(largest difference {:.1e}), ",
                            worst_multi)
              : fmt::format("**but the multiloop disk margin differs from the smaller SISO disk margin by up to {:.3g}**, ",
                            worst_multi);
  text += worst_lat < 1e-6 ? fmt::format("each loop-at-a-time margin equals its loop's SISO margin ({:.1e}), ", worst_lat)
                           : fmt::format("**a loop-at-a-time margin differs from its SISO margin by {:.3g}**, ", worst_lat);
  text += "so the coupling cannot reduce stability robustness, and neither can the feed-forward (its margin columns repeat MPA's). ";
  for (const char* mode : {"paper", "identified"}) {
    const RobustnessRow* mpa = find_row(r, mode, "MPA");
    const RobustnessRow* ff = find_row(r, mode, "MPA + feed-forward");
    if (!mpa || !ff || mpa->sensitivity_entries.size() != 2 || ff->sensitivity_entries.size() != 2) continue;
    const lti::DiskMargin& ml = mpa->coupled.output_multiloop.margin;
    const bool yaw_worse = mpa->yaw_loop.disk.alpha <= mpa->heave_loop.disk.alpha;
    text += fmt::format(
        "On the {} models with the MPA gains the classical margins are {} dB / {:.1f}° (heave) and {} dB / {:.1f}° (yaw); "
        "the disk margins of the loops alone are α = {:.3f} (±{:.2f} dB, ±{:.1f}°) and α = {:.3f} (±{:.2f} dB, ±{:.1f}°), and "
        "the coupled loop's multiloop margin is α = {:.3f}: the {} loop's, a simultaneous ±{:.2f} dB and ±{:.1f}° in every "
        "channel. The coupling shows in performance instead: σ̄(S_o) peaks at Ms = {:.3f} against |S| peaks of {:.3f} "
        "(heave) and {:.3f} (yaw) for the loops alone, and the off-diagonal |S_o(ψ, z)|, the heading error per unit depth "
        "command, peaks at {:.3f} rad/m ({:.3f} rad/m with the feed-forward, Ms {:.3f}). ",
        mode, num(mpa->heave_loop.classical.gain_margin_db), mpa->heave_loop.classical.phase_margin_deg,
        num(mpa->yaw_loop.classical.gain_margin_db), mpa->yaw_loop.classical.phase_margin_deg, mpa->heave_loop.disk.alpha,
        mpa->heave_loop.disk.gain_margin_high_db(), mpa->heave_loop.disk.phase_margin_deg, mpa->yaw_loop.disk.alpha,
        mpa->yaw_loop.disk.gain_margin_high_db(), mpa->yaw_loop.disk.phase_margin_deg, ml.alpha, yaw_worse ? "yaw" : "heave",
        ml.gain_margin_high_db(), ml.phase_margin_deg, mpa->coupled.sensitivity_peak.value,
        mpa->sensitivity_entries[0][0].value, mpa->sensitivity_entries[1][1].value, mpa->sensitivity_entries[1][0].value,
        ff->sensitivity_entries[1][0].value, ff->coupled.sensitivity_peak.value);
  }
  if (const RobustnessRow* own = find_row(r, "paper", "paper MPA"))
    text += fmt::format(
        "With the paper's own MPA gains on its models (Table 5 as computed: GM {} / {} dB, PM {:.1f}° heave and {:.1f}° "
        "yaw) the multiloop margin is α = {:.3f}, ±{:.2f} dB with ±{:.1f}°. ",
        num(own->heave_loop.classical.gain_margin_db), num(own->yaw_loop.classical.gain_margin_db),
        own->heave_loop.classical.phase_margin_deg, own->yaw_loop.classical.phase_margin_deg,
        own->coupled.output_multiloop.margin.alpha, own->coupled.output_multiloop.margin.gain_margin_high_db(),
        own->coupled.output_multiloop.margin.phase_margin_deg);
  text += fmt::format(
      "The disk margins are smaller than the classical margins suggest: {} of the {} distinct loops have an infinite "
      "classical gain margin, yet their disks allow only ±{:.2f} to ±{:.2f} dB once the phase may vary too; ",
      classical_inf, loops, disk_db_lo, disk_db_hi);
  text += disk_pm_above == 0
              ? fmt::format("no disk's phase margin exceeds the classical one (the widest gap: the {}). ", pm_gap_text)
              : fmt::format("**{} disks' phase margins exceed the classical ones**. ", disk_pm_above);
  text += "The paper's claim holds in the sense that the coupling does not erode the stability margins, and only in that "
          "sense: it says nothing about how much heading the heave loop disturbs, which is what Scenario I and the "
          "feed-forward address.";
  return text;
}

}  // namespace

// The empirical CDF of one metric over an ensemble: the finite values sorted, at (i + 1) / N; a
// curve that stops below 1 says the rest never reached the value (failed or never settled).
Series cdf_series(const std::string& label, const std::vector<ensemble::SampleOutcome>& outcomes, std::size_t metric) {
  std::vector<double> x;
  for (const ensemble::SampleOutcome& o : outcomes)
    if (const double v = ensemble::metric(o, metric); std::isfinite(v)) x.push_back(v);
  std::sort(x.begin(), x.end());
  std::vector<double> y;
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back(static_cast<double>(i + 1) / static_cast<double>(outcomes.size()));
  return line(label, x, y, "steps");
}

std::size_t metric_index(const std::string& name) {
  const std::vector<std::string>& names = ensemble::metric_names();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

Figure ensemble_figure(const std::string& name, const UncertainVehicles& u, const std::vector<std::pair<std::string, double>>& panels,
                       const std::string& title, const std::string& caption) {
  Figure f = start(name, title, caption);
  for (const auto& [metric, limit] : panels) {
    Panel p;
    p.title = metric;
    p.xlabel = metric;
    p.ylabel = "fraction of vehicles";
    p.y_range = std::pair{0.0, 1.0};
    if (std::isfinite(limit)) p.vlines = {limit};
    for (const EnsembleRun& run : u.runs) p.series.push_back(cdf_series(run.label, run.outcomes, metric_index(metric)));
    f.panels.push_back(p);
  }
  f.columns = panels.size() > 1 ? 2 : 1;
  return f;
}

std::string rate_text(const ensemble::PassRate& p) {
  return fmt::format("{:.0f} % [{:.0f}, {:.0f}]", 100.0 * p.rate, 100.0 * p.interval.lo, 100.0 * p.interval.hi);
}

Table pass_rate_table(const UncertainVehicles& u) {
  Table t;
  t.caption = "Pass rates on the ensemble (95 % Wilson interval), and whether the nominal vehicle meets all specs";
  t.header = {"controller"};
  for (const ensemble::PassRate& p : u.runs.front().summary.pass) t.header.push_back(p.spec);
  t.header.push_back("nominal");
  t.align = "l" + std::string(t.header.size() - 1, 'r');
  for (const EnsembleRun& run : u.runs) {
    std::vector<std::string> row{run.label};
    for (const ensemble::PassRate& p : run.summary.pass) row.push_back(rate_text(p));
    row.push_back(run.nominal.all() ? "met" : "missed");
    t.rows.push_back(row);
  }
  return t;
}

Table percentile_table(const UncertainVehicles& u) {
  Table t;
  t.caption = "Percentiles 5 / 50 / 95 and the worst vehicle (inf: failed or never settled)";
  t.header = {"metric"};
  for (const EnsembleRun& run : u.runs) t.header.push_back(run.label);
  t.align = "l" + std::string(u.runs.size(), 'r');
  auto v = [](double x) { return std::isfinite(x) ? num(x, 3) : std::string("inf"); };
  for (std::size_t m = 0; m < ensemble::metric_names().size(); ++m) {
    std::vector<std::string> row{ensemble::metric_names()[m]};
    for (const EnsembleRun& run : u.runs) {
      const ensemble::MetricSummary& s = run.summary.metrics[m];
      row.push_back(fmt::format("{} / {} / {}; {}", v(s.p5), v(s.p50), v(s.p95), v(s.worst)));
    }
    t.rows.push_back(row);
  }
  return t;
}

Table driver_table(const UncertainVehicles& u, const EnsembleRun& run) {
  Table t;
  t.caption = "What drives the " + run.label + " controller's misses: Spearman's rho of each parameter against the worst spec "
              "ratio, the five largest (|rho| below about " + fmt::format("{:.2f}", 2.0 / std::sqrt(static_cast<double>(run.outcomes.size()))) +
              " is indistinguishable from no effect)";
  t.header = {"parameter", "rho (score)", "rho (failing)", "range"};
  t.align = "lrrl";
  for (std::size_t k = 0; k < std::min<std::size_t>(5, run.summary.drivers.size()); ++k) {
    const ensemble::Driver& d = run.summary.drivers[k];
    std::string range;
    for (const vehicle::ParameterDistribution& p : u.uncertainty.parameters)
      if (p.key == d.parameter) range = fmt::format("{} .. {} (nominal {})", num(p.lo, 4), num(p.hi, 4), num(p.nominal, 4));
    t.rows.push_back({d.parameter, fixed(d.rho_score, 2), fixed(d.rho_failure, 2), range});
  }
  return t;
}

std::string uncertain_paragraph(const UncertainVehicles& u) {
  const EnsembleRun* best = &u.runs.front();
  for (const EnsembleRun& run : u.runs)
    if (run.summary.pass.back().rate > best->summary.pass.back().rate) best = &run;
  std::string text;
  for (const EnsembleRun& run : u.runs) {
    const ensemble::PassRate& all = run.summary.pass.back();
    text += fmt::format("{}{}: all specs on {} of {} vehicles ({}), nominal {}", text.empty() ? "" : "; ", run.label, all.passed, all.total,
                        rate_text(all), run.nominal.all() ? "met" : "missed");
  }
  const EnsembleRun& paper_mpa = u.runs.size() > 1 ? u.runs[1] : u.runs.front();
  const ensemble::PassRate* weakest = &paper_mpa.summary.pass.front();
  for (const ensemble::PassRate& p : paper_mpa.summary.pass)
    if (p.spec != "all" && p.rate < weakest->rate) weakest = &p;
  std::string robust;
  const EnsembleRun* engineered = nullptr;
  const EnsembleRun* robust_run = nullptr;
  for (const EnsembleRun& run : u.runs) {
    if (run.label == "engineered MPA") engineered = &run;
    if (run.label == "robust MPA") robust_run = &run;
  }
  if (engineered && robust_run) {
    const ensemble::PassRate* weakest_robust = &robust_run->summary.pass.front();
    for (const ensemble::PassRate& p : robust_run->summary.pass)
      if (p.spec != "all" && p.rate < weakest_robust->rate) weakest_robust = &p;
    robust = fmt::format(
        " The all-spec pass rate is {} with the paper's ITAE (MPA), {} when the cost carries the thrusters' limits, noise "
        "and the specs (engineered MPA, tuned on the nominal model) and {} when that cost is tuned for the worst tenth of "
        "other vehicles' linearisations (robust MPA), whose weakest spec is {} ({}).",
        rate_text(paper_mpa.summary.pass.back()), rate_text(engineered->summary.pass.back()), rate_text(robust_run->summary.pass.back()),
        weakest_robust->spec, rate_text(*weakest_robust));
  }
  return fmt::format(
      "{}. The paper tuned each loop on one linear model; on the vehicles a builder really has the MPA gains most often miss "
      "{} ({}), and what moves the misses most is {} (rho {:.2f}). The best pass rate here is {}'s.{}",
      text, weakest->spec, rate_text(*weakest), paper_mpa.summary.drivers.front().parameter, paper_mpa.summary.drivers.front().rho_score,
      best->label, robust);
}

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

  if (!r.experiments.empty())
    figs.push_back(experiments_figure("fig05_experiments", r,
                                      "The four open-loop experiments: the multistep inputs and the measured depth and heading "
                                      "(training solid, validation dashed), as the paper's Fig 5."));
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
  const RobustnessRow* primary_mpa = find_row(r, r.primary, "MPA");
  std::vector<const RobustnessRow*> primary_rows;
  for (const char* c : {"MPRL", "MPA", "MPA + feed-forward"})
    if (const RobustnessRow* row = find_row(r, r.primary, c)) primary_rows.push_back(row);
  if (!primary_rows.empty())
    figs.push_back(sigma_figure("fig_robust_sigma", primary_rows,
                                "Largest singular value of S_o and T_o of the coupled loop over a log grid spanning the "
                                "closed-loop poles (MPA + feed-forward dashed), with the computed peaks Ms and Mt."));
  if (primary_mpa)
    figs.push_back(disk_figure("fig_robust_disks", *primary_mpa,
                               "Every simultaneous gain and phase variation inside a curve leaves the loop stable: the disk "
                               "D(alpha, 0) of each loop alone and the multiloop disk (each channel varied independently "
                               "within it), with the classical phase margins at 0 dB for comparison."));

  if (r.uncertain) {
    figs.push_back(ensemble_figure("fig_uncertain_steps", *r.uncertain,
                                   {{"heave.settling_time_s", control::heave_specs.max_settling_time_s},
                                    {"heave.overshoot_pct", control::heave_specs.max_overshoot_pct},
                                    {"yaw.settling_time_s", control::yaw_specs.max_settling_time_s},
                                    {"yaw.overshoot_pct", control::yaw_specs.max_overshoot_pct}},
                                   "Step characteristics over the uncertain vehicles",
                                   "Cumulative distributions over the ensemble of the 2 % settling time and the overshoot of "
                                   "each axis's step, one curve per controller; dashed verticals at the Section 5 limits. A "
                                   "curve that stops below 1 has vehicles that never settled."));
    figs.push_back(ensemble_figure("fig_uncertain_yaw", *r.uncertain,
                                   {{"scenario1.yaw_peak_rad", std::nan("")}, {"scenario1.yaw_rms_rad", std::nan("")}},
                                   "Heading pushed off by the dives (Scenario I) over the uncertain vehicles",
                                   "Cumulative distributions of the peak and RMS heading error in Scenario I: the coupling "
                                   "on every vehicle of the ensemble, one curve per controller."));
  }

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
    for (const ModeResults& m : r.modes)
      if (const RobustnessRow* row = find_row(r, m.mode, "MPA"))
        t.rows.push_back({m.mode + " MPA, coupled loop", fmt::format("multiloop disk margin {} (loops alone: heave {:.3f}, yaw {:.3f}); Ms {:.3f}, Mt {:.3f}",
                                                                     disk_text(row->coupled.output_multiloop.margin),
                                                                     row->heave_loop.disk.alpha, row->yaw_loop.disk.alpha,
                                                                     row->coupled.sensitivity_peak.value,
                                                                     row->coupled.complementary_peak.value)});
    if (r.uncertain)
      for (const EnsembleRun& run : r.uncertain->runs)
        t.rows.push_back({"uncertain vehicles, " + run.label,
                          fmt::format("all specs on {} ({} vehicles)", rate_text(run.summary.pass.back()), run.outcomes.size())});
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
    figure(doc, "fig05_experiments");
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
        "MPRL: closed-loop step characteristics over a {0}×{0} grid of (kp, ki); the lowest gains that meet Tp, Ts and %OS "
        "with a 10 % margin (or half the grid's best margin when that is less; docs/tuning.md). MPA: {1} agents, {2} iterations, {3} seeded runs, ITAE of the unit step over {4:g} s on the digital loop "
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
      Table en;
      en.caption = "Beside Table 3, the engineered design on the " + m.mode +
                   " models: MPA on the engineered cost (ITAE of a 0.5 m / 0.5 rad step through the thrusters' limits + "
                   "noise + effort + Section 5 specs, docs/tuning.md), the same budget, bounds [1, 2000]";
      en.header = {"axis", "runs", "kp", "ki", "cost", "ITAE term", "Tp (s)", "Ts (s)", "%OS", "on bound"};
      en.align = "lrrrrrrrrc";
      for (const AxisDesign* d : {&m.heave, &m.yaw}) {
        if (!d->engineered) continue;
        const tune::CampaignResult& c = *d->engineered;
        const tune::EngineeredTerms& et = d->engineered_terms;
        en.rows.push_back({d->axis, std::to_string(c.runs.size()), fixed(c.best.kp, 1), fixed(c.best.ki, 1), num(c.best.cost, 6),
                           num(et.itae, 6), fixed(et.peak_time_s, 2), fixed(et.settling_time_s, 2), fixed(et.overshoot_pct, 1),
                           c.best_on_bound ? "yes" : "no"});
      }
      if (!en.rows.empty()) doc.table(en);
    }
    figure(doc, "fig15_mprl_heave");
    figure(doc, "fig16_mprl_yaw");
    figure(doc, "fig_convergence");
  }

  doc.heading(2, "4. Analysis: Tables 4 and 5");
  doc.paragraph("Each computed column has its verdict against Section 5 (Tp, Ts 2 %, %OS; infinite gain margin; phase "
                "margin ≥ 60° in at least one axis — the per-axis verdict below says whether this axis has it). The gain "
                "margin spec is the paper's \"infinite\": a finite margin such as the identified yaw loops' ≈ 20 dB (from "
                "that model's high-frequency zero) is comfortable in practice but short of it, and is marked so. "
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
    t.caption = "Scenario metrics (RMS and peak of the deviation from the setpoint over the run; effort as the command's deviation from trim)";
    t.header = {"scenario", "controller", "depth error RMS (m)", "depth error peak (m)", "yaw error RMS (rad)", "yaw error peak (rad)",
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

  doc.heading(2, "7. Robustness: disk margins of the coupled loop");
  if (!r.robustness.empty()) {
    doc.paragraph(
        "The paper's Table 5 margins are those of each SISO loop with the other axis ignored. Here each controller is also "
        "analysed as the 2 × 2 heave-yaw loop, the coupling model included (outputs [z, ψ], inputs [u_heave, u_yaw]): "
        "balanced disk margins (skew 0, as MATLAB's `diskmargin`) of each loop alone, loop-at-a-time at the plant input "
        "and output (one channel perturbed, the other closed), multiloop (both channels perturbed at once, from the μ upper "
        "bound; \"(grid)\" marks a peak not certified over all frequencies), and the peaks Ms and Mt of the largest "
        "singular value of S_o and T_o. See docs/robustness.md.");
    for (const ModeResults& m : r.modes)
      if (!robustness_rows(r, m.mode).empty()) doc.table(robustness_table(r, m.mode));
    doc.table(sensitivity_table(r));
    figure(doc, "fig_robust_sigma");
    figure(doc, "fig_robust_disks");
    doc.paragraph(robustness_paragraph(r));
  }

  if (r.uncertain) {
    const UncertainVehicles& u = *r.uncertain;
    doc.heading(2, "8. Uncertain vehicles");
    doc.paragraph(fmt::format(
        "Each controller flown on {} vehicles drawn from the built-in MicroROV's uncertainty ({} parameters: mass, added mass "
        "and inertia, drags, buoyancy, the coupling torques, the tether, thruster gains, dead bands and lags, sensor noise and "
        "bias; {} sampling, seed {}; docs/uncertainty.md argues every range). On each: a heave step 1 -> 1.5 m and a yaw step "
        "0 -> 0.5 rad judged against Section 5 (Tp, %OS, 2 % Ts), and Scenarios I and II; nonlinear, closed loop, sensors "
        "on. The margins are the linear analysis's (section 7), not judged per vehicle. {}",
        u.runs.front().outcomes.size(), u.uncertainty.parameters.size(), vehicle::to_string(u.uncertainty.sampling), u.seed,
        u.robust_tuning));
    doc.table(pass_rate_table(u));
    doc.table(percentile_table(u));
    doc.table(driver_table(u, u.runs.size() > 1 ? u.runs[1] : u.runs.front()));
    figure(doc, "fig_uncertain_steps");
    figure(doc, "fig_uncertain_yaw");
    doc.paragraph(uncertain_paragraph(u));
  }

  doc.heading(2, "Run");
  doc.code(fmt::format("microrov reproduce --out {} --models {} --seed {} --runs {} --agents {} --iterations {} --ensemble {}", s.out,
                       s.models, s.seed, s.runs, s.agents, s.iterations, s.ensemble));
  {
    std::vector<std::string> items;
    for (const auto& [stage, secs] : r.timings_s) items.push_back(fmt::format("{}: {:.2f} s", stage, secs));
    doc.bullets(items);
  }
  report::write_report(doc, out);
}

}  // namespace microrov::cli
