#include "reproduce.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.hpp"
#include "microrov/io/atomic_file.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/vehicle/record.hpp"
#include "reproduce_pipeline.hpp"

namespace microrov::cli {

namespace {

struct ReproduceArgs {
  ReproduceSettings s;
  bool quiet = false, json = false, no_peers = false, no_figures = false;
};

void run(ReproduceArgs a) {
  ReproduceSettings& s = a.s;
  if (s.out.empty()) throw InputError("--out: a directory is required");
  if (s.runs < 1) throw InputError("--runs: at least 1");
  if (s.agents < 8) throw InputError("--agents: at least 8");
  if (s.iterations < 1) throw InputError("--iterations: at least 1");
  check_range(s.runs, 1, max_count, "--runs");
  check_range(s.agents, 8, max_count, "--agents");
  check_range(s.iterations, 1, max_count, "--iterations");
  if (!(s.horizon_s > 0.0)) throw InputError("--horizon: must be positive");
  check_range(s.horizon_s, 0.0, max_horizon_s, "--horizon", "s");
  if (s.decimate < 1) throw InputError("--decimate: at least 1");
  if (s.mprl_steps < 5) throw InputError("--mprl-steps: at least 5");
  check_range(static_cast<double>(s.decimate), 1, 1000, "--decimate");
  check_range(s.mprl_steps, 5, 400, "--mprl-steps");  // as design's --grid
  check_range(static_cast<double>(s.ensemble), 0, 1000000, "--ensemble");  // as robust --ensemble
  s.peers = !a.no_peers;
  s.figures = !a.no_figures;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(s.out) / "data", ec);
  if (ec) throw std::runtime_error(s.out + ": cannot create the output directory (" + ec.message() + ")");
  fs::create_directories(fs::path(s.out) / "models", ec);

  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto progress = [&](const std::string& stage, double done) {
    if (a.quiet) return;
    fmt::print(stderr, "[{:3.0f} %] {:6.2f} s  {}\n", 100.0 * done, elapsed(), stage);
    std::fflush(stderr);
  };

  Results r = run_pipeline(s, progress);

  progress("writing data, models and results.json", 0.9);
  const auto tw = std::chrono::steady_clock::now();
  for (const auto& [name, rec] : r.experiments) rec.write((fs::path(s.out) / "data" / (name + ".csv")).string());
  for (const ScenarioRun& run : r.scenarios) run.record.write((fs::path(s.out) / scenario_file(run)).string());
  nlohmann::json j = results_json(r);
  for (const auto& [key, m] : j["identification"].items())
    io::write_file_atomically((fs::path(s.out) / "models" / (key + ".json")).string(), io::json_text(m) + "\n");
  progress(s.figures ? "report: figures (gnuplot), report.md, report.html" : "report: report.md, report.html", 0.92);
  write_report(r, j);
  r.timings_s["report"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count();
  r.timings_s["total"] = elapsed();
  j["timings_s"] = r.timings_s;
  io::write_file_atomically((fs::path(s.out) / "results.json").string(), io::json_text(j) + "\n");
  progress(fmt::format("done: {}", (fs::path(s.out) / "report.html").string()), 1.0);

  if (a.json) {
    nlohmann::json summary{{"out", s.out}, {"results", (fs::path(s.out) / "results.json").string()},
                           {"report", (fs::path(s.out) / "report.html").string()}, {"settings", j["settings"]},
                           {"timings_s", j["timings_s"]}};
    if (j.contains("feed_forward")) summary["feed_forward"] = j["feed_forward"];
    nlohmann::json gains = nlohmann::json::object();
    for (const auto& [mode, m] : j["design"].items())
      for (const char* axis : {"heave", "yaw"})
        for (const auto& l : m[axis]["loops"]) gains[mode][axis][l["controller"].get<std::string>()] = {l["kp"], l["ki"]};
    summary["gains"] = gains;
    nlohmann::json ids = nlohmann::json::object();
    for (const auto& [key, m] : j["identification"].items())
      ids[key] = {{"structure", m["structure"]}, {"fit_pct", m["fit_pct"]}, {"validation_fit_pct", m["validation"]["fit_pct"]},
                  {"acf_pass", m["resid"]["acf_pass"]}, {"ccf_pass", m["resid"]["ccf_pass"]}};
    summary["identification"] = ids;
    fmt::print("{}\n", io::json_text(summary));
  } else if (a.quiet) {
    // nothing
  } else {
    fmt::print("report: {}\nresults: {}\n", (fs::path(s.out) / "report.html").string(), (fs::path(s.out) / "results.json").string());
  }
}

}  // namespace

void add_reproduce(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* sub = app.add_subcommand("reproduce", "The paper's workflow end to end on the built-in MicroROV, with a report");
  sub->add_option("--out", args->s.out, "Output directory")->default_val("out");
  sub->add_option("--models", args->s.models,
                  "both: identify, then design on the identified and on the paper's models; paper or identified: one of them")
      ->default_val("both");
  sub->add_option("--seed", args->s.seed, "Seed of the experiments, the sensor noise and the optimisers")->default_val(1);
  sub->add_option("--runs", args->s.runs, "Seeded runs per optimiser (Table 3: 10)")->default_val(10);
  sub->add_option("--agents", args->s.agents, "Agents per optimiser (Table 3: 50)")->default_val(50);
  sub->add_option("--iterations", args->s.iterations, "MPA iterations; every algorithm gets 2 N T evaluations (Table 3: 50)")
      ->default_val(50);
  sub->add_option("--horizon", args->s.horizon_s, "ITAE horizon in seconds")->default_val(30.0);
  sub->add_option("--decimate", args->s.decimate, "Identification rate: keep every N-th 50 Hz sample")->default_val(10);
  sub->add_option("--mprl-steps", args->s.mprl_steps, "MPRL grid points per gain")->default_val(60);
  sub->add_option("--ensemble", args->s.ensemble, "Uncertain vehicles each controller flies in section 8 (0: no section 8)")
      ->default_val(200);
  sub->add_flag("--no-peers", args->no_peers, "MPA only: skip the pagmo peers");
  sub->add_flag("--no-figures", args->no_figures, "Skip the gnuplot figures");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->add_flag("--json", args->json, "Print a JSON summary on stdout");
  sub->callback([args] { run(*args); });
}

}  // namespace microrov::cli
