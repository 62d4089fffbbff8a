#include "robust_ensemble.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli_support.hpp"
#include "ensemble_json.hpp"
#include "microrov/ensemble/ensemble.hpp"
#include "microrov/io/atomic_file.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/scaleout/cluster.hpp"
#include "microrov/scaleout/slice.hpp"
#include "microrov/vehicle/config.hpp"

namespace microrov::cli {

namespace {

using nlohmann::json;

constexpr std::size_t max_ensemble = 1000000;

struct Setup {
  vehicle::VehicleParams nominal;
  std::string vehicle_source;
  vehicle::Uncertainty uncertainty;
};

Setup resolve(const EnsembleArgs& a) {
  if (a.size == 0) throw InputError("--ensemble: at least 1 vehicle");
  // A million vehicles is about an hour on one 2-core machine and its outcomes 200 MB on rank 0;
  // a larger campaign is several runs with other --ensemble-seed values.
  if (a.size > max_ensemble)
    throw InputError(fmt::format("--ensemble: {} vehicles; at most {} in one run (split it over --ensemble-seed values)", a.size, max_ensemble));
  check_range(a.threads, 0, 1024, "--threads");  // each thread flies one sample at a time: more than cores only costs memory
  Setup s;
  s.nominal = a.config.empty() ? vehicle::default_params() : vehicle::load_config(a.config);
  s.vehicle_source = a.config.empty() ? "<built-in microrov.toml>" : a.config;
  // The distributions: --uncertainty's, else the vehicle file's own table, else the built-in one.
  if (!a.uncertainty.empty()) {
    s.uncertainty = vehicle::load_uncertainty(a.uncertainty, s.nominal);
    if (!s.uncertainty.declared) throw InputError(a.uncertainty + ": has no [uncertainty] table (docs/uncertainty.md)");
  } else if (!a.config.empty()) {
    s.uncertainty = vehicle::load_uncertainty(a.config, s.nominal);
  }
  if (a.uncertainty.empty() && !s.uncertainty.declared) s.uncertainty = vehicle::default_uncertainty(s.nominal);
  if (a.sampling == "latin_hypercube") s.uncertainty.sampling = vehicle::Sampling::latin_hypercube;
  else if (a.sampling == "monte_carlo") s.uncertainty.sampling = vehicle::Sampling::monte_carlo;
  else if (!a.sampling.empty()) throw InputError("--sampling: '" + a.sampling + "' is not latin_hypercube or monte_carlo");
  if (!a.worst_dir.empty() && std::filesystem::exists(a.worst_dir) && !std::filesystem::is_directory(a.worst_dir))
    throw InputError("--worst-dir: " + a.worst_dir + " is not a directory");
  return s;
}

json specs_json(const control::AxisSpecs& s) {
  return {{"max_peak_time_s", s.max_peak_time_s}, {"max_overshoot_pct", s.max_overshoot_pct}, {"max_settling_time_s", s.max_settling_time_s}};
}

std::string text(double x, const char* unit = "") {
  if (std::isinf(x)) return "inf";
  return fmt::format("{:.4g}{}", x, unit);
}

std::string replay_command(const ensemble::SampleOutcome& o, const ensemble::Gains& g, const std::string& file) {
  return fmt::format("microrov simulate --scenario 1 --config {} --seed {} --heave-pi {:.17g},{:.17g} --yaw-pi {:.17g},{:.17g} "
                     "--heave-to-yaw-ff {:.17g} --out scenario1.csv",
                     file, o.sensor_seed, g.heave.kp, g.heave.ki, g.yaw.kp, g.yaw.ki, g.heave_to_yaw_ff);
}

// A CSV field: empty for NaN or Inf (a failed run, a step that never settles), the one "missing"
// of the project's CSVs.
std::string field(double v, int digits) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : std::string(); }

std::string csv_text(const std::vector<ensemble::SampleOutcome>& outcomes, const vehicle::Uncertainty& u,
                     const std::vector<std::vector<double>>& values) {
  std::ostringstream os;
  os << "index,sensor_seed";
  for (const auto& p : u.parameters) os << "," << p.key;
  os << ",failure";
  for (const std::string& m : ensemble::metric_names()) os << "," << m;
  os << ",pass_heave,pass_yaw,pass_all,score\n";
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const ensemble::SampleOutcome& o = outcomes[i];
    os << o.index << "," << o.sensor_seed;
    for (double v : values[i]) os << "," << field(v, 17);
    os << "," << (o.completed() ? "" : ensemble::to_string(o.failure));
    for (std::size_t m = 0; m < ensemble::metric_names().size(); ++m) os << "," << field(ensemble::metric(o, m), 10);
    os << "," << (o.completed() && o.heave_pass.all()) << "," << (o.completed() && o.yaw_pass.all()) << "," << o.all() << ","
       << field(o.score, 10) << "\n";
  }
  return os.str();
}

}  // namespace

void run_ensemble(const EnsembleArgs& a, const ensemble::Gains& g, const json& gains) {
  const Setup s = resolve(a);
  const vehicle::EnsembleDesign d = vehicle::design(s.uncertainty, a.size, a.seed);
  const ensemble::Experiments e;
  const unsigned threads = a.threads ? a.threads : std::max(1u, std::thread::hardware_concurrency());

  // Each rank flies a contiguous block of the samples; rank 0 also the nominal vehicle, gathers
  // the outcomes in index order and reports. A sample is the same on any rank (seed and index).
  scaleout::Cluster& cluster = scaleout::cluster();
  const auto start = std::chrono::steady_clock::now();
  const scaleout::Slice mine = scaleout::block(a.size, cluster.rank(), cluster.size());
  std::vector<double> local;
  for (const ensemble::SampleOutcome& o : ensemble::run_samples(s.nominal, s.uncertainty, d, mine.begin, mine.end, g, e, threads)) {
    const std::vector<double> v = o.to_numbers();
    local.insert(local.end(), v.begin(), v.end());
  }
  const ensemble::SampleOutcome nominal = cluster.is_root() ? ensemble::run_sample(s.nominal, a.seed, g, e) : ensemble::SampleOutcome{};
  const std::vector<double> all = cluster.gather(local, 0);
  if (!cluster.is_root()) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<ensemble::SampleOutcome> outcomes;
  for (std::size_t i = 0; i < a.size; ++i) outcomes.push_back(ensemble::SampleOutcome::from_numbers(all.data() + i * ensemble::SampleOutcome::numbers));

  std::vector<std::vector<double>> values;
  values.reserve(a.size);
  for (std::size_t i = 0; i < a.size; ++i) values.push_back(vehicle::sample(s.nominal, s.uncertainty, d, i).values);
  const ensemble::Summary sum = ensemble::summarise(outcomes, s.uncertainty, values, a.worst);

  // The worst samples as vehicle files that replay exactly.
  std::vector<std::string> worst_files;
  if (!a.worst_dir.empty()) {
    std::filesystem::create_directories(a.worst_dir);
    for (std::size_t k = 0; k < sum.worst.size(); ++k) {
      const ensemble::SampleOutcome& o = outcomes[sum.worst[k]];
      const std::string file = (std::filesystem::path(a.worst_dir) / fmt::format("worst_{}.toml", k + 1)).string();
      const std::string comment = fmt::format(
          "Sample {} of an ensemble of {} ({}, seed {}) of {} with the distributions of {}.\n"
          "Rank {} of the worst: score {} (worst spec ratio; above 1 fails){}.\nReplay: {}",
          o.index, a.size, vehicle::to_string(d.sampling), a.seed, s.vehicle_source, s.uncertainty.source, k + 1, text(o.score),
          o.completed() ? "" : std::string(", ") + ensemble::to_string(o.failure), replay_command(o, g, file));
      io::write_file_atomically(
          file, vehicle::format_config(ensemble::as_flown(vehicle::sample(s.nominal, s.uncertainty, d, o.index).params, e), comment));
      worst_files.push_back(file);
    }
  }
  if (!a.csv.empty()) io::write_file_atomically(a.csv, csv_text(outcomes, s.uncertainty, values));

  std::size_t trim = 0, diverged = 0, error = 0;
  for (const ensemble::SampleOutcome& o : outcomes) {
    trim += o.failure == ensemble::Failure::cannot_trim;
    diverged += o.failure == ensemble::Failure::diverged;
    error += o.failure == ensemble::Failure::error;
  }
  if (a.json) {
    json worst = json::array();
    for (std::size_t k = 0; k < sum.worst.size(); ++k) {
      json w = outcome_json(outcomes[sum.worst[k]]);
      w["file"] = k < worst_files.size() ? json(worst_files[k]) : json(nullptr);
      worst.push_back(w);
    }
    const json j{{"ensemble", {{"size", a.size},
                               {"seed", a.seed},
                               {"sampling", vehicle::to_string(d.sampling)},
                               {"vehicle", s.vehicle_source},
                               {"uncertainty", s.uncertainty.source},
                               {"parameters", parameters_json(s.uncertainty)}}},
                 {"gains", gains},
                 {"experiments", {{"depth_m", e.depth_m}, {"heave_step_m", e.heave_step_m}, {"yaw_step_rad", e.yaw_step_rad},
                                  {"step_horizon_s", e.step_horizon_s}, {"scenarios", {1, 2}}, {"sensors", "on"}}},
                 {"specs", {{"heave", specs_json(e.heave)}, {"yaw", specs_json(e.yaw)}}},
                 {"nominal", outcome_json(nominal)},
                 {"failed", {{"total", sum.failed}, {"cannot_trim", trim}, {"diverged", diverged}, {"error", error}}},
                 {"pass_rates", pass_rates_json(sum)},
                 {"metrics", metrics_json(sum)},
                 {"drivers", drivers_json(sum)},
                 {"worst", worst},
                 {"csv", a.csv.empty() ? json(nullptr) : json(a.csv)},
                 {"timing", {{"seconds", seconds}, {"vehicles_per_second", static_cast<double>(a.size + 1) / seconds},
                             {"processes", cluster.size()}, {"threads", threads}}}};
    std::cout << io::json_text(j) << "\n";
    return;
  }
  fmt::print("ensemble    {} vehicles of {} ({}, seed {}), {} uncertain parameters from {}\n", a.size, s.vehicle_source,
             vehicle::to_string(d.sampling), a.seed, s.uncertainty.parameters.size(), s.uncertainty.source);
  fmt::print("gains       heave PI {:g},{:g}, yaw PI {:g},{:g}, feed-forward {:.6g}\n", g.heave.kp, g.heave.ki, g.yaw.kp, g.yaw.ki,
             g.heave_to_yaw_ff);
  fmt::print("experiments heave step {:g} -> {:g} m, yaw step 0 -> {:g} rad ({:g} s each), Scenarios I and II; sensors on\n", e.depth_m,
             e.depth_m + e.heave_step_m, e.yaw_step_rad, e.step_horizon_s);
  fmt::print("nominal     heave Tp {} %OS {} Ts {}; yaw Tp {} %OS {} Ts {}; all specs {}\n\n", text(nominal.heave.peak_time_s, " s"),
             text(nominal.heave.overshoot_pct), text(nominal.heave.settling_time_s, " s"), text(nominal.yaw.peak_time_s, " s"),
             text(nominal.yaw.overshoot_pct), text(nominal.yaw.settling_time_s, " s"), nominal.all() ? "met" : "MISSED");
  fmt::print("pass rates (95 % Wilson interval)\n");
  for (const ensemble::PassRate& p : sum.pass)
    fmt::print("  {:<22} {:>6}/{:<6} {:>6.1f} %  [{:.1f}, {:.1f}]\n", p.spec, p.passed, p.total, 100.0 * p.rate, 100.0 * p.interval.lo,
               100.0 * p.interval.hi);
  if (sum.failed) fmt::print("  failed samples: {} cannot trim, {} diverged, {} errors\n", trim, diverged, error);
  fmt::print("\n  {:<26} {:>9} {:>9} {:>9} {:>9}\n", "metric", "p5", "p50", "p95", "worst");
  for (const ensemble::MetricSummary& m : sum.metrics)
    fmt::print("  {:<26} {:>9} {:>9} {:>9} {:>9}\n", m.metric, text(m.p5), text(m.p50), text(m.p95), text(m.worst));
  fmt::print("\ndrivers (Spearman rho of the parameter against the worst spec ratio, and against failing)\n");
  for (std::size_t k = 0; k < std::min<std::size_t>(5, sum.drivers.size()); ++k)
    fmt::print("  {:<44} {:>+6.2f}  {:>+6.2f}\n", sum.drivers[k].parameter, sum.drivers[k].rho_score, sum.drivers[k].rho_failure);
  fmt::print("\nworst samples\n");
  for (std::size_t k = 0; k < sum.worst.size(); ++k) {
    const ensemble::SampleOutcome& o = outcomes[sum.worst[k]];
    fmt::print("  #{:<6} score {}{}{}\n", o.index, text(o.score), o.completed() ? "" : std::string(" (") + ensemble::to_string(o.failure) + ")",
               k < worst_files.size() ? " -> " + worst_files[k] : std::string());
  }
  fmt::print("\ntime        {:.2f} s, {:.1f} vehicles/s on {} process{} x {} thread{}\n", seconds, static_cast<double>(a.size + 1) / seconds,
             cluster.size(), cluster.size() == 1 ? "" : "es", threads, threads == 1 ? "" : "s");
}

}  // namespace microrov::cli
