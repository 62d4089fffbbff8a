#include "identify.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/lti/lti.hpp"
#include "microrov/sysid/sysid.hpp"

namespace microrov::cli {

namespace {

using nlohmann::json;

struct IdentifyArgs {
  std::string data, input, output, model, orders;
  std::vector<std::string> data_files;  // --data as given: several when a pattern matched several logs
  double ts = 0.0;
  std::string validate;
  std::string time_column = "t";
  std::string detrend = sysid::to_string(sysid::default_detrend);
  std::string time_unit = "s";
  double jitter_tol = 0.01;
  bool resample = false;
  std::string initial_condition = "estimate";
  std::string criterion = "aic";
  int max_iterations = 20;
  double tolerance = 0.01;
  int max_lag = 25;
  int decimate = 1;
  bool json = false;
};

std::vector<std::string> split_names(const std::string& text, const std::string& what) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text + ",") {
    if (c == ',') {
      if (cur.empty()) throw InputError(what + ": empty column name in '" + text + "'");
      out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur.push_back(c);
    }
  }
  return out;
}

int parse_order(const std::string& token) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || ptr != token.data() + token.size() || v < 0)
    throw InputError("--orders: '" + token + "' is not a non-negative whole number");
  return v;
}

// "3,2,2,1" or with ranges "1:4,1:3,1".
std::vector<sysid::OrderRange> parse_orders(const std::string& text) {
  std::vector<sysid::OrderRange> out;
  std::string tok;
  auto flush = [&] {
    if (tok.empty()) return;
    const auto colon = tok.find(':');
    if (colon == std::string::npos) {
      const int v = parse_order(tok);
      out.push_back({v, v});
    } else {
      const int lo = parse_order(tok.substr(0, colon)), hi = parse_order(tok.substr(colon + 1));
      if (hi < lo) throw InputError("--orders: range '" + tok + "' is empty");
      out.push_back({lo, hi});
    }
    tok.clear();
  };
  for (char c : text) {
    if (c == ',' || c == ' ') flush();
    else tok.push_back(c);
  }
  flush();
  if (out.empty()) throw InputError("--orders: no orders given");
  return out;
}

json poly_json(const lti::Poly& p) { return json(p); }

json std_json(const lti::Poly& p) {
  json a = json::array();
  for (double v : p) a.push_back(number(v));
  return a;
}

// SISO: the polynomial itself; several inputs: one per input.
json per_input(const std::vector<lti::Poly>& ps, bool std_dev) {
  if (ps.size() == 1) return std_dev ? std_json(ps[0]) : poly_json(ps[0]);
  json a = json::array();
  for (const lti::Poly& p : ps) a.push_back(std_dev ? std_json(p) : poly_json(p));
  return a;
}

json resid_json(const sysid::ResidResult& r, std::size_t inputs) {
  json j{{"acf_pass", r.acf_pass},
         {"ccf_pass", r.ccf_pass},
         {"bound", r.acf_bound},
         {"lags", r.lags},
         {"acf", r.acf},
         {"acf_violations", r.acf_violations},
         {"max_abs_acf", r.max_abs_acf},
         {"confidence", 0.99},
         {"samples", r.samples}};
  if (inputs == 1) {
    j["ccf"] = r.ccf[0];
    j["ccf_bound"] = r.ccf_bound[0];
    j["ccf_violations"] = r.ccf_violations[0];
    j["ccf_violations_positive_lags"] = r.ccf_violations_positive[0];
  } else {
    j["ccf"] = r.ccf;
    j["ccf_bound"] = r.ccf_bound;
    j["ccf_violations"] = r.ccf_violations;
    j["ccf_violations_positive_lags"] = r.ccf_violations_positive;
  }
  return j;
}

std::string poly_text(const lti::Poly& p, const char* var) {
  std::string s;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double c = p[k];
    if (c == 0.0 && p.size() > 1) continue;
    const std::string mag = fmt::format("{:.5g}", std::abs(c));
    const std::string term = k == 0 ? mag : fmt::format("{} {}^-{}", mag, var, k);
    if (s.empty()) s = (c < 0 ? "-" : "") + term;
    else s += (c < 0 ? " - " : " + ") + term;
  }
  return s.empty() ? "0" : s;
}

std::string resid_text(const sysid::ResidResult& r) {
  std::string s = fmt::format("ACF {} ({} of {} lags outside +/-{:.4g})", r.acf_pass ? "pass" : "FAIL", r.acf_violations,
                              r.lags.size() / 2, r.acf_bound);
  for (std::size_t i = 0; i < r.ccf.size(); ++i)
    s += fmt::format(", CCF {} ({} of {} lags outside +/-{:.4g})", r.ccf_violations[i] == 0 ? "pass" : "FAIL",
                     r.ccf_violations[i], r.lags.size(), r.ccf_bound[i]);
  return s;
}

// A data file as read, before detrending, with what reading found about its time base.
struct Loaded {
  sysid::IdData raw;
  sysid::CsvReport report;
};

Loaded load(const std::string& path, const std::vector<std::string>& inputs, const IdentifyArgs& a, sysid::TimeUnit unit) {
  sysid::CsvOptions co;
  co.time_column = a.time_column;
  co.ts = a.ts;
  co.time_unit = unit;
  co.jitter_tolerance = a.jitter_tol;
  co.resample = a.resample;
  Loaded l;
  l.raw = sysid::downsample(sysid::read_csv(path, inputs, a.output, co, &l.report), static_cast<std::size_t>(a.decimate));
  sysid::require_excitation(l.raw);  // before detrending, so that a constant input is named as such
  return l;
}

json time_json(const sysid::CsvReport& r, const IdentifyArgs& a) {
  if (!r.time_column) return nullptr;
  return {{"column", a.time_column},
          {"unit", a.time_unit},
          {"median_interval_s", r.median_interval_s},
          {"max_jitter_s", r.max_jitter_s},
          {"max_jitter_pct", 100.0 * r.max_jitter_fraction()},
          {"max_jitter_line", r.max_jitter_line},
          {"jitter_tolerance_pct", 100.0 * a.jitter_tol},
          {"resampled", r.resampled},
          {"resample_method", r.resampled ? json(r.resample_method) : json(nullptr)}};
}

std::string time_text(const sysid::CsvReport& r, const IdentifyArgs& a) {
  // Below a millionth of the interval, the jitter is the rounding of the printed times.
  const std::string jitter = r.max_jitter_fraction() < 1e-6
                                 ? std::string("uniform (to the printed digits)")
                                 : fmt::format("largest jitter {:.3g} s ({:.3g} % of it, line {})", r.max_jitter_s,
                                               100.0 * r.max_jitter_fraction(), r.max_jitter_line);
  std::string s = fmt::format("column '{}' in {}: median interval {:g} s, {}; tolerance {:g} %", a.time_column, a.time_unit,
                              r.median_interval_s, jitter, 100.0 * a.jitter_tol);
  if (r.resampled) s += fmt::format("; resampled onto a uniform grid by {}", r.resample_method);
  return s;
}

// Both residual tests on the estimation data: "passes both tests", "fails the ACF", ...
std::string verdict(const sysid::ResidResult& r) {
  if (r.acf_pass && r.ccf_pass) return "passes both residual tests";
  if (!r.acf_pass && !r.ccf_pass) return "fails both residual tests";
  return r.acf_pass ? "fails the CCF test" : "fails the ACF test";
}

void run(const IdentifyArgs& a) {
  if (a.data.empty()) throw InputError("--data: a CSV file is required");
  if (a.ts < 0.0 || !std::isfinite(a.ts)) throw InputError("--ts: the sample time must be positive");
  if (a.max_iterations < 0) throw InputError("--max-iterations: must be >= 0");
  check_range(a.max_iterations, 0, max_count, "--max-iterations");
  if (!(a.tolerance >= 0.0)) throw InputError("--tolerance: must be >= 0");
  if (a.max_lag < 1) throw InputError("--max-lag: must be >= 1");
  check_range(a.max_lag, 1, max_count, "--max-lag");
  if (a.decimate < 1) throw InputError("--decimate: must be >= 1");
  if (!(a.jitter_tol >= 0.0 && a.jitter_tol < 1.0)) throw InputError("--jitter-tol: must be a fraction in [0, 1) of the median interval");
  sysid::ModelType type;
  sysid::DetrendType dt;
  sysid::TimeUnit unit;
  sysid::EstimateOptions opt;
  sysid::Criterion criterion;
  try {
    type = sysid::parse_model_type(a.model);
    dt = sysid::parse_detrend(a.detrend);
    unit = sysid::parse_time_unit(a.time_unit);
    opt.initial_condition = sysid::parse_initial_condition(a.initial_condition);
    criterion = sysid::parse_criterion(a.criterion);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  opt.search.max_iterations = a.max_iterations;
  opt.search.tolerance = a.tolerance;
  const std::vector<std::string> inputs = split_names(a.input, "--input");
  if ((type == sysid::ModelType::oe || type == sysid::ModelType::tf) && inputs.size() != 1)
    throw InputError("--input: " + a.model + " models take one input");
  const std::vector<sysid::OrderRange> ranges = parse_orders(a.orders);

  const Loaded est_raw = load(a.data, inputs, a, unit);
  const sysid::IdData est = sysid::detrend(est_raw.raw, dt);
  std::vector<std::string> warnings = est_raw.report.warnings;
  std::optional<Loaded> val_raw;
  std::optional<sysid::IdData> val;
  if (!a.validate.empty()) {
    val_raw = load(a.validate, inputs, a, unit);
    val = sysid::detrend(val_raw->raw, dt);
    warnings.insert(warnings.end(), val_raw->report.warnings.begin(), val_raw->report.warnings.end());
    if (std::abs(val->ts - est.ts) > 1e-6 * est.ts)
      throw InputError(a.validate + ": sample time " + fmt::format("{:g}", val->ts) + " s differs from " + a.data + "'s " +
                       fmt::format("{:g}", est.ts) + " s");
  }
  if (criterion == sysid::Criterion::validation && !val) throw InputError("--criterion validation needs --validate");

  // An order range means: search, then keep the best.
  std::vector<int> orders;
  std::vector<sysid::OrderCandidate> search;
  bool ranged = false;
  for (const sysid::OrderRange& r : ranges) ranged = ranged || r.hi > r.lo;
  if (ranged) {
    try {
      search = sysid::select_order(type, est, val ? &*val : nullptr, ranges, criterion, opt);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--orders: ") + e.what());
    }
    if (search.empty() || !search.front().error.empty())
      throw InputError("--orders: no candidate could be estimated" +
                       (search.empty() ? std::string() : " (" + search.front().error + ")"));
    orders = search.front().orders;
  } else {
    for (const sysid::OrderRange& r : ranges) orders.push_back(r.lo);
  }
  const sysid::Identified m = sysid::estimate(type, est, orders, opt);
  const sysid::EstimationReport& rep = m.report();
  // A model whose simulation diverges has no fit: reported as null, not as a failure to identify.
  auto fit = [&](const sysid::IdData& d, int horizon) -> std::optional<double> {
    try {
      return sysid::compare(m, d, horizon).fit_pct;
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  };
  const std::optional<double> fit_sim = fit(est, sysid::infinite_horizon), fit_1 = fit(est, 1);
  sysid::ResidOptions ro;
  ro.max_lag = a.max_lag;
  const sysid::ResidResult res = sysid::resid(m, est, ro);

  // The same model structure estimated with the other detrend choices: a residual verdict that
  // depends on the choice is a property of the data's offsets and drift, not of the model.
  struct DetrendCheck {
    sysid::DetrendType type;
    std::optional<sysid::ResidResult> res;
    std::string error;
  };
  std::vector<DetrendCheck> checks;
  for (const sysid::DetrendType other : {sysid::DetrendType::none, sysid::DetrendType::constant, sysid::DetrendType::linear}) {
    if (other == dt) {
      checks.push_back({dt, res, ""});
      continue;
    }
    try {
      const sysid::IdData d = sysid::detrend(est_raw.raw, other);
      checks.push_back({other, sysid::resid(sysid::estimate(type, d, orders, opt), d, ro), ""});
    } catch (const std::exception& e) {
      checks.push_back({other, std::nullopt, e.what()});
    }
  }
  for (const DetrendCheck& c : checks) {
    if (c.type == dt || !c.res || (c.res->acf_pass && c.res->ccf_pass) == (res.acf_pass && res.ccf_pass)) continue;
    warnings.push_back(fmt::format("the residual verdict depends on the detrend: with {} the model {}, with {} it {} (--detrend)",
                                   sysid::to_string(dt), verdict(res), sysid::to_string(c.type), verdict(*c.res)));
  }

  // Discrete and continuous forms.
  sysid::PolyModel pm = m.poly ? *m.poly : sysid::to_discrete(*m.tf, est.ts);
  std::vector<sysid::ContinuousModel> cont;
  std::string cont_error;
  if (m.tf) {
    cont.push_back({m.tf->tf(), 0.0, false});
  } else {
    try {
      for (std::size_t i = 0; i < pm.inputs(); ++i) cont.push_back(sysid::to_continuous(pm, i));
    } catch (const std::exception& e) {
      cont.clear();
      cont_error = e.what();
    }
  }

  std::optional<double> vfit_sim, vfit_1;
  std::optional<sysid::ResidResult> vres;
  if (val) {
    vfit_sim = fit(*val, sysid::infinite_horizon);
    vfit_1 = fit(*val, 1);
    vres = sysid::resid(m, *val, ro);
  }

  std::vector<std::string> names;
  Eigen::VectorXd values, stds;
  if (m.poly) {
    names = m.poly->parameter_names();
    values = m.poly->parameters();
    stds = m.poly->standard_deviations();
  } else {
    for (int j = 0; j <= m.tf->nz(); ++j) names.push_back("num" + std::to_string(j));
    for (int i = 1; i <= m.tf->np(); ++i) names.push_back("den" + std::to_string(i));
    values = m.tf->parameters();
    stds = m.tf->standard_deviations();
  }

  if (a.json) {
    json j;
    j["data"] = {{"file", a.data},     {"input", inputs},         {"output", a.output}, {"samples", est.size()},
                 {"ts", est.ts},       {"detrend", sysid::to_string(dt)}, {"decimate", a.decimate},
                 {"time", time_json(est_raw.report, a)}};
    json dcheck = json::array();
    for (const DetrendCheck& c : checks) {
      json x{{"detrend", sysid::to_string(c.type)}};
      if (c.res) x.update({{"acf_pass", c.res->acf_pass}, {"ccf_pass", c.res->ccf_pass}, {"verdict", verdict(*c.res)}});
      else x["error"] = c.error;
      dcheck.push_back(x);
    }
    j["detrend_check"] = dcheck;
    j["warnings"] = warnings;
    json model{{"type", a.model}, {"orders", orders}, {"order_names", sysid::order_names(type)}, {"ts", pm.ts},
               {"A", poly_json(pm.a)}, {"B", per_input(pm.b, false)}, {"C", poly_json(pm.c)}, {"nk", pm.nk},
               {"noise_variance", number(m.poly ? m.poly->noise_variance : m.tf->noise_variance)}};
    if (type == sysid::ModelType::oe || type == sysid::ModelType::tf) model["F"] = per_input(pm.f, false);
    if (m.poly) {
      model["A_std"] = std_json(m.poly->a_std());
      model["B_std"] = per_input(m.poly->b_std(), true);
      model["C_std"] = std_json(m.poly->c_std());
      if (type == sysid::ModelType::oe) model["F_std"] = per_input(m.poly->f_std(), true);
    }
    model["poles"] = complex_list(lti::poles(pm.input_tf(0)));
    if (cont.empty()) {
      model["continuous"] = nullptr;
      model["continuous_error"] = cont_error;
    } else {
      auto cj = [&](const sysid::ContinuousModel& c) {
        json x = model_json(c.tf);
        x["iodelay"] = c.iodelay_s;
        x["states_added"] = c.states_added;
        if (m.tf) {
          x["num_std"] = std_json(m.tf->num_std());
          x["den_std"] = std_json(m.tf->den_std());
        }
        return x;
      };
      if (cont.size() == 1) {
        model["continuous"] = cj(cont[0]);
      } else {
        json arr = json::array();
        for (const auto& c : cont) arr.push_back(cj(c));
        model["continuous"] = arr;
      }
    }
    j["model"] = model;
    json params = json::array();
    for (std::size_t k = 0; k < names.size(); ++k)
      params.push_back({{"name", names[k]},
                        {"value", values(static_cast<Eigen::Index>(k))},
                        {"std", number(stds(static_cast<Eigen::Index>(k)))}});
    j["parameters"] = params;
    json hist = json::array();
    for (const auto& h : rep.history)
      hist.push_back({{"iteration", h.iteration},
                      {"loss", h.loss},
                      {"expected_improvement_pct", h.expected_improvement_pct},
                      {"step", h.step_norm},
                      {"direction", h.direction}});
    j["estimation"] = {{"method", rep.method},
                       {"initial_condition", rep.initial_condition},
                       {"termination", rep.termination},
                       {"iterations", rep.iterations},
                       {"initial_loss", number(rep.initial_loss)},
                       {"history", hist},
                       {"samples", rep.samples},
                       {"parameters", rep.parameters},
                       {"loss", number(rep.criteria.loss)},
                       {"mse", number(rep.criteria.loss)},
                       {"fpe", number(rep.criteria.fpe)},
                       {"aic", number(rep.criteria.aic)},
                       {"naic", number(rep.criteria.naic)},
                       {"aicc", number(rep.criteria.aicc)},
                       {"bic", number(rep.criteria.bic)},
                       {"fit_pct_prediction", rep.fit_pct}};
    j["fit_pct"] = number(fit_sim);
    j["fit_pct_1step"] = number(fit_1);
    j["resid"] = resid_json(res, inputs.size());
    j["resid"]["max_lag"] = a.max_lag;
    if (val) {
      j["validation"] = {{"file", a.validate},
                         {"samples", val->size()},
                         {"time", time_json(val_raw->report, a)},
                         {"fit_pct", number(vfit_sim)},
                         {"fit_pct_1step", number(vfit_1)},
                         {"resid", resid_json(*vres, inputs.size())}};
    } else {
      j["validation"] = nullptr;
    }
    if (ranged) {
      json cands = json::array();
      for (const auto& c : search) {
        json x{{"orders", c.orders}};
        if (c.error.empty()) {
          x.update({{"loss", number(c.criteria.loss)},
                    {"fpe", number(c.criteria.fpe)},
                    {"aic", number(c.criteria.aic)},
                    {"bic", number(c.criteria.bic)},
                    {"fit_pct", c.fit_pct},
                    {"validation_fit_pct", c.validation_fit_pct ? json(*c.validation_fit_pct) : json(nullptr)},
                    {"parameters", c.parameters}});
          if (criterion == sysid::Criterion::residuals) x["resid_pass"] = c.resid_pass;
        } else {
          x["error"] = c.error;
        }
        cands.push_back(x);
      }
      j["order_search"] = {{"criterion", sysid::to_string(criterion)}, {"candidates", cands}};
    }
    std::cout << io::json_text(j) << "\n";
    return;
  }

  std::string in_list;
  for (const auto& n : inputs) in_list += (in_list.empty() ? "" : ", ") + n;
  fmt::print("data        {}: {} -> {}, {} samples, Ts = {:g} s, detrend {}\n", a.data, in_list, a.output, est.size(), est.ts,
             sysid::to_string(dt));
  if (est_raw.report.time_column) fmt::print("time        {}\n", time_text(est_raw.report, a));
  if (ranged) {
    fmt::print("order search by {} ({} candidates), best first:\n", sysid::to_string(criterion), search.size());
    for (std::size_t k = 0; k < search.size() && k < 10; ++k) {
      const auto& c = search[k];
      std::string o;
      for (int v : c.orders) o += (o.empty() ? "" : " ") + std::to_string(v);
      if (!c.error.empty()) fmt::print("  [{}]  failed: {}\n", o, c.error);
      else
        fmt::print("  [{}]  AIC {:.6g}  FPE {:.4g}  fit {:.1f} %{}{}\n", o, c.criteria.aic, c.criteria.fpe, c.fit_pct,
                   c.validation_fit_pct ? fmt::format("  validation {:.1f} %", *c.validation_fit_pct) : std::string(),
                   criterion == sysid::Criterion::residuals ? (c.resid_pass ? "  residuals pass" : "  residuals fail") : "");
    }
  }
  std::string o;
  for (int v : orders) o += (o.empty() ? "" : " ") + std::to_string(v);
  fmt::print("model       {} [{}] ({})\n", a.model, o, sysid::order_names(type));
  fmt::print("method      {}\n", rep.method);
  if (!rep.termination.empty()) fmt::print("            {} iterations: {}\n", rep.iterations, rep.termination);
  if (m.poly) {
    fmt::print("  A(z) = {}\n", poly_text(pm.a, "z"));
    for (std::size_t i = 0; i < pm.inputs(); ++i)
      fmt::print("  B{}(z) = {}\n", pm.inputs() > 1 ? std::to_string(i + 1) : std::string(), poly_text(pm.b[i], "z"));
    if (pm.nc() > 0) fmt::print("  C(z) = {}\n", poly_text(pm.c, "z"));
    for (std::size_t i = 0; i < pm.inputs(); ++i)
      if (pm.nf(i) > 0) fmt::print("  F(z) = {}\n", poly_text(pm.f[i], "z"));
  }
  fmt::print("parameters  {:>14} {:>14}\n", "value", "std dev");
  for (std::size_t k = 0; k < names.size(); ++k)
    fmt::print("  {:<10}{:>14.6g} {:>14.4g}\n", names[k], values(static_cast<Eigen::Index>(k)), stds(static_cast<Eigen::Index>(k)));
  if (cont.empty()) fmt::print("continuous  none: {}\n", cont_error);
  for (std::size_t i = 0; i < cont.size(); ++i) {
    fmt::print("continuous  G{}(s) = {}{}\n", cont.size() > 1 ? std::to_string(i + 1) : std::string(), cont[i].tf.to_string(),
               cont[i].iodelay_s > 0 ? fmt::format("  with delay {:g} s", cont[i].iodelay_s) : std::string());
  }
  auto pct = [](const std::optional<double>& f) {
    if (!f) return std::string("none (output diverges)");
    return std::abs(*f) < 1e6 ? fmt::format("{:.2f} %", *f) : fmt::format("{:.3g} % (unstable model?)", *f);
  };
  fmt::print("fit         {} simulation, {} one-step prediction (estimation data)\n", pct(fit_sim), pct(fit_1));
  fmt::print("loss        V = {:.6g}, FPE = {:.6g}, AIC = {:.6g}, BIC = {:.6g} (N = {}, d = {})\n", rep.criteria.loss,
             rep.criteria.fpe, rep.criteria.aic, rep.criteria.bic, rep.samples, rep.parameters);
  fmt::print("resid       {}\n", resid_text(res));
  if (val) {
    fmt::print("validation  {}: {} simulation, {} one-step prediction\n", a.validate, pct(vfit_sim), pct(vfit_1));
    if (val_raw->report.time_column) fmt::print("            time {}\n", time_text(val_raw->report, a));
    fmt::print("            {}\n", resid_text(*vres));
  }
  for (const std::string& w : warnings) fmt::print("warning     {}\n", w);
}

}  // namespace

void add_identify(CLI::App& app) {
  auto args = std::make_shared<IdentifyArgs>();
  CLI::App* sub = app.add_subcommand("identify", "Identify a model (tf, arx, armax, oe, iv4) from a telemetry CSV");
  sub->add_option("--data", args->data_files, "Estimation data: CSV with a header row (of several, the newest is used)")->required();
  sub->add_option("--input", args->input, "Input column (several, comma-separated, for arx/armax/iv4)")->required();
  sub->add_option("--output", args->output, "Output column")->required();
  sub->add_option("--model", args->model, "tf, arx, armax, oe or iv4")->required();
  sub->add_option("--orders", args->orders,
                  "tf: np,nz; arx/iv4: na,nb,nk; armax: na,nb,nc,nk; oe: nb,nf,nk. LO:HI searches a range")
      ->required();
  sub->add_option("--ts", args->ts, "Sample time in seconds (needed when the file has no time column)");
  sub->add_option("--validate", args->validate, "Validation data (same columns): fit and residual tests on it");
  sub->add_option("--time", args->time_column, "Time column")->default_val("t");
  sub->add_option("--time-unit", args->time_unit, "Unit of the time column: s, ms or us")->default_val("s");
  sub->add_option("--jitter-tol", args->jitter_tol,
                  "Accepted time-stamp jitter, a fraction of the median interval (beyond it: refused, or --resample)")
      ->default_val(0.01);
  sub->add_flag("--resample", args->resample,
                "Jitter beyond --jitter-tol: put the record on a uniform grid at the median interval by linear interpolation");
  sub->add_option("--detrend", args->detrend,
                  "none, mean or linear (removed from both data sets; mean, as MATLAB's detrend of iddata)")
      ->default_val(sysid::to_string(sysid::default_detrend));
  sub->add_option("--initial-condition", args->initial_condition, "estimate or zero (armax, oe, tf)")->default_val("estimate");
  sub->add_option("--criterion", args->criterion, "Order search: aic, fpe, bic, validation, or residuals (the smallest model that passes both residual tests)")->default_val("aic");
  sub->add_option("--max-iterations", args->max_iterations, "Prediction-error search iterations")->default_val(20);
  sub->add_option("--tolerance", args->tolerance, "Stop when the expected improvement is below this % of the loss")
      ->default_val(0.01);
  sub->add_option("--max-lag", args->max_lag, "Residual correlation lags")->default_val(25);
  sub->add_option("--decimate", args->decimate,
                  "Keep every N-th sample (no filter; for inputs held on the coarse grid, as the open-loop experiment's)")
      ->default_val(1);
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->callback([args] {
    args->data = newest_file(args->data_files, "--data");
    run(*args);
  });
}

}  // namespace microrov::cli
