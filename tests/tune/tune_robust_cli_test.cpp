// `microrov tune --robust`: the ensemble options, the `robust` object of the JSON, and bad input
// refused with exit code 2 naming the option.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;

const std::string fast = " --agents 8 --iterations 3 --runs 2";

void expect_refused(const std::string& args, const std::string& message) {
  const auto r = run_cli("tune " + args + fast);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  EXPECT_TRUE(r.out.empty()) << args;
}

TEST(TuneRobustCli, BadInputIsRefusedNamingTheOption) {
  expect_refused("--robust 0", "--robust: the ensemble needs at least 1 sample");
  expect_refused("--robust -3", "--robust");
  expect_refused("--robust 4 --aggregate cvar:1.5", "--aggregate: 'cvar:1.5'");
  expect_refused("--robust 4 --aggregate cvar:x", "--aggregate: 'cvar:x'");
  expect_refused("--robust 4 --aggregate cvar:1", "--aggregate: 'cvar:1'");
  expect_refused("--robust 4 --aggregate median", "--aggregate: 'median' is not an aggregate; use mean, worst or cvar:ALPHA");
  expect_refused("--robust 4 --model paper:heave", "--robust: the plants are the sampled vehicles");
  expect_refused("--robust 4 --num 1 --den '1 1'", "drop --model and --num/--den");
  expect_refused("--robust 4 --evaluator nonlinear --model paper:yaw", "--robust: the plants are the sampled vehicles");
  expect_refused("--aggregate worst", "--aggregate: only with --robust N");
  expect_refused("--ensemble-seed 3", "--ensemble-seed: only with --robust N");
  expect_refused("--uncertainty some.toml", "--uncertainty: only with --robust N");
  expect_refused("--robust 4 --uncertainty /nonexistent/u.toml", "u.toml");
  expect_refused("--robust 4 --evaluator exact", "--evaluator: 'exact'");
}

TEST(TuneRobustCli, JsonHasTheRobustObjectAndRecordsTheSeeds) {
  const std::string args = "tune --robust 6 --aggregate cvar:0.5 --ensemble-seed 9 --seed 4 --json" + fast;
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& rob = j["robust"];
  EXPECT_EQ(rob["samples"], 6);
  EXPECT_EQ(rob["seed"], 9);
  EXPECT_EQ(rob["sampling"], "latin_hypercube");
  EXPECT_EQ(rob["aggregate"], "cvar:0.5");
  EXPECT_EQ(rob["uncertainty"], "<built-in microrov.toml>");
  EXPECT_EQ(rob["nominal"], "<built-in microrov.toml>");
  EXPECT_GE(rob["parameters"].get<int>(), 25);
  const double mean = rob["costs"]["mean"], worst = rob["costs"]["worst"], p95 = rob["costs"]["p95"];
  EXPECT_LE(mean, p95);
  EXPECT_LE(p95, worst);
  // The campaign minimised CVaR at 0.5 of the ensemble: between the mean and the worst.
  EXPECT_GE(j["best"]["cost"].get<double>(), mean * (1 - 1e-12));
  EXPECT_LE(j["best"]["cost"].get<double>(), worst * (1 + 1e-12));
  EXPECT_GT(rob["nominal_cost"].get<double>(), 0.0);
  EXPECT_EQ(j["settings"]["model"], "ensemble:6");
  EXPECT_EQ(j["settings"]["seed"], 4);
  EXPECT_EQ(j["runs"][0]["evaluations"], 2 * 8 * 3);
  // Reproducible from the two seeds; another ensemble seed is another ensemble.
  EXPECT_EQ(json::parse(run_cli(args).out)["robust"], rob);
  const auto other = run_cli("tune --robust 6 --aggregate cvar:0.5 --ensemble-seed 10 --seed 4 --json" + fast);
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(json::parse(other.out)["robust"]["costs"], rob["costs"]);
  // The text output says it too.
  const auto text = run_cli("tune --robust 3 --aggregate worst --axis yaw" + fast);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("robust 3 vehicles (latin_hypercube, ensemble seed 1"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("aggregate worst"), std::string::npos) << text.out;
}

TEST(TuneRobustCli, UncertaintyComesFromTheFileTheConfigOrTheBuiltIn) {
  const std::string dir = ::testing::TempDir() + "microrov-tune-robust-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/vehicle.toml") << "[rigid_body]\nmass_kg = 1.7\n"
                                          "[uncertainty]\nsampling = \"monte_carlo\"\n"
                                          "[uncertainty.rigid_body]\nmass_kg = { uniform_pct = 5 }\n"
                                          "[uncertainty.heave]\nlinear_drag_n_s_per_m = { uniform_pct = 10 }\n";
  std::ofstream(dir + "/u.toml") << "[uncertainty.heave]\nlinear_drag_n_s_per_m = { uniform_pct = 20 }\n";
  std::ofstream(dir + "/plain.toml") << "[rigid_body]\nmass_kg = 1.7\n";
  std::ofstream(dir + "/bad.toml") << "[uncertainty.rigid_body]\nmas_kg = { uniform_pct = 5 }\n";

  auto r = run_cli("tune --robust 4 --config " + dir + "/vehicle.toml --json" + fast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json rob = json::parse(r.out)["robust"];
  EXPECT_EQ(rob["uncertainty"], dir + "/vehicle.toml");
  EXPECT_EQ(rob["nominal"], dir + "/vehicle.toml");
  EXPECT_EQ(rob["sampling"], "monte_carlo");
  EXPECT_EQ(rob["parameters"], 2);

  r = run_cli("tune --robust 4 --config " + dir + "/vehicle.toml --uncertainty " + dir + "/u.toml --json" + fast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  rob = json::parse(r.out)["robust"];
  EXPECT_EQ(rob["uncertainty"], dir + "/u.toml");
  EXPECT_EQ(rob["parameters"], 1);

  r = run_cli("tune --robust 4 --config " + dir + "/plain.toml --json" + fast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["robust"]["uncertainty"], "<built-in microrov.toml>");

  expect_refused("--robust 4 --uncertainty " + dir + "/plain.toml", "--uncertainty: " + dir + "/plain.toml has no [uncertainty] parameters");
  expect_refused("--robust 4 --uncertainty " + dir + "/bad.toml", "bad.toml:2: key 'uncertainty.rigid_body.mas_kg'");
  std::filesystem::remove_all(dir);
}

TEST(TuneRobustCli, NonlinearEnsembleAndEveryAlgorithm) {
  auto r = run_cli("tune --robust 2 --evaluator nonlinear --aggregate worst --agents 8 --iterations 2 --runs 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["settings"]["evaluator"], "nonlinear");
  EXPECT_EQ(j["robust"]["samples"], 2);
  EXPECT_DOUBLE_EQ(j["robust"]["costs"]["worst"].get<double>(), j["best"]["cost"].get<double>());
  r = run_cli("tune --robust 3 --algorithm all --agents 8 --iterations 2 --runs 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = json::parse(r.out);
  ASSERT_EQ(j["algorithms"].size(), 8u);
  for (const json& row : j["algorithms"]) EXPECT_EQ(row["robust"]["samples"], 3) << row["algorithm"];
  r = run_cli("tune --robust 3 --algorithm pso_gen --json" + fast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["runs"][0]["evaluations"], 2 * 8 * 3);
}

}  // namespace
}  // namespace microrov
