// The `microrov identify` CLI on simulator records: the keys of the CLI contract, the
// cross-validation, and bad input exiting 2 with a message naming the culprit.
#include <gtest/gtest.h>

#include <filesystem>

#include <chrono>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;

std::string tmp(const std::string& name) { return ::testing::TempDir() + "identify_cli_" + std::to_string(::getpid()) + "_" + name; }

// Open-loop heave records, made once per test program.
const std::string& record(int seed) {
  static std::string paths[3];
  std::string& p = paths[seed];
  if (p.empty()) {
    p = tmp("ol" + std::to_string(seed) + ".csv");
    const auto r = run_cli("simulate --scenario open-loop --axis heave --seed " + std::to_string(seed) + " --out " + p);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  return p;
}

std::string identify(const std::string& args) { return "identify --data " + record(1) + " --input u_heave --output yaw_rad " + args; }

TEST(IdentifyCli, ArmaxWithCrossValidationHasTheContractKeys) {
  const auto r = run_cli(identify("--model armax --orders 3,2,2,1 --validate " + record(2) + " --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& m = j["model"];
  EXPECT_EQ(m["type"], "armax");
  EXPECT_DOUBLE_EQ(m["ts"].get<double>(), 0.02);
  ASSERT_EQ(m["A"].size(), 4u);  // 1 + a1 z^-1 + a2 z^-2 + a3 z^-3
  EXPECT_EQ(m["A"][0], 1.0);
  ASSERT_EQ(m["B"].size(), 3u);  // the nk = 1 leading zero, then nb = 2 coefficients
  EXPECT_EQ(m["B"][0], 0.0);
  ASSERT_EQ(m["C"].size(), 3u);
  EXPECT_EQ(m["C"][0], 1.0);
  EXPECT_EQ(m["A_std"][0], 0.0);
  EXPECT_GT(m["A_std"][1].get<double>(), 0.0);
  ASSERT_TRUE(m["continuous"].is_object()) << m.dump();
  EXPECT_TRUE(m["continuous"]["num"].is_array());
  EXPECT_EQ(m["continuous"]["den"][0], 1.0);
  EXPECT_EQ(j["parameters"].size(), 7u);
  EXPECT_EQ(j["parameters"][0]["name"], "a1");
  EXPECT_GT(j["parameters"][0]["std"].get<double>(), 0.0);

  EXPECT_GE(j["fit_pct"].get<double>(), 85.0);
  EXPECT_GE(j["validation"]["fit_pct"].get<double>(), 85.0);
  const json& res = j["resid"];
  EXPECT_TRUE(res["acf_pass"].is_boolean());
  EXPECT_TRUE(res["ccf_pass"].get<bool>());
  EXPECT_NEAR(res["bound"].get<double>(), 2.58 / std::sqrt(7501.0), 1e-12);
  ASSERT_EQ(res["lags"].size(), 51u);
  EXPECT_EQ(res["lags"][0], -25);
  EXPECT_EQ(res["lags"][50], 25);
  EXPECT_EQ(res["acf"][25], 1.0);
  EXPECT_TRUE(j["validation"]["resid"]["ccf_pass"].is_boolean());

  const json& e = j["estimation"];
  EXPECT_GE(e["iterations"].get<int>(), 1);
  EXPECT_EQ(e["history"].size(), e["iterations"].get<std::size_t>());
  EXPECT_FALSE(e["termination"].get<std::string>().empty());
  for (const char* k : {"loss", "fpe", "aic", "naic", "aicc", "bic"}) EXPECT_TRUE(e[k].is_number()) << k;
  EXPECT_EQ(e["parameters"], 9);  // 7 coefficients and 2 estimated initial conditions
}

TEST(IdentifyCli, TransferFunctionIsItsOwnContinuousForm) {
  const auto r = run_cli(identify("--model tf --orders 2,1 --validate " + record(2) + " --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& c = j["model"]["continuous"];
  ASSERT_EQ(c["num"].size(), 2u);
  ASSERT_EQ(c["den"].size(), 3u);
  EXPECT_EQ(c["den"][0], 1.0);
  EXPECT_EQ(c["num_std"].size(), 2u);
  EXPECT_EQ(j["model"]["A"], json::array({1.0}));  // its zero-order-hold form as B/F at the data's Ts
  EXPECT_EQ(j["model"]["F"].size(), 3u);
  EXPECT_GE(j["validation"]["fit_pct"].get<double>(), 85.0);
  EXPECT_EQ(j["model"]["orders"], json::array({2, 1}));
}

TEST(IdentifyCli, OrderRangesAreSearched) {
  const auto r = run_cli(identify("--model arx --orders 1:3,1:2,1 --criterion bic --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["order_search"]["candidates"].size(), 6u);
  EXPECT_EQ(j["order_search"]["criterion"], "bic");
  EXPECT_EQ(j["model"]["orders"], j["order_search"]["candidates"][0]["orders"]);
  EXPECT_TRUE(j["validation"].is_null());
}

TEST(IdentifyCli, HumanReadableReport) {
  const auto r = run_cli(identify("--model oe --orders 2,2,1 --validate " + record(2)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"model       oe [2 2 1]", "F(z) = 1", "continuous  G(s) =", "fit ", "resid       ACF", "validation  "})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

// The record with its time column rewritten by f (the other fields as they are); header as given.
std::string rewrite_times(const std::string& name, const std::string& prelude, double (*f)(double, std::size_t)) {
  std::ifstream in(record(1));
  const std::string out = tmp(name);
  std::ofstream o(out);
  o << prelude;
  std::string line;
  std::getline(in, line);
  o << line << "\n";
  char buf[40];
  for (std::size_t k = 0; std::getline(in, line); ++k) {
    const auto comma = line.find(',');
    std::snprintf(buf, sizeof buf, "%.17g", f(std::stod(line.substr(0, comma)), k));
    o << buf << line.substr(comma) << "\n";
  }
  return out;
}

json identify_json(const std::string& data, const std::string& args) {
  const auto r = run_cli("identify --data " + data + " --input u_heave --output yaw_rad --json " + args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json();
}

TEST(IdentifyCli, CommentLinesBeforeTheHeaderAreSkippedAndTheDefaultDetrendIsTheMean) {
  const std::string p = rewrite_times("comments.csv", "# pool test 12\n# heave open loop\n\n", [](double t, std::size_t) { return t; });
  const json j = identify_json(p, "--model arx --orders 3,2,1");
  const json ref = identify_json(record(1), "--model arx --orders 3,2,1");
  EXPECT_EQ(j["model"]["A"], ref["model"]["A"]);
  EXPECT_EQ(j["data"]["samples"], ref["data"]["samples"]);
  EXPECT_EQ(j["data"]["detrend"], "mean");  // MATLAB's detrend(data) for iddata
  EXPECT_EQ(j["detrend_check"].size(), 3u);
}

TEST(IdentifyCli, JitterWithinTheToleranceIsAcceptedAndReported) {
  // Every fourth time stamp 0.1 ms late: 0.5 % of the 20 ms interval.
  const std::string p = rewrite_times("jitter.csv", "", [](double t, std::size_t k) { return k % 4 == 2 ? t + 1e-4 : t; });
  const json j = identify_json(p, "--model arx --orders 3,2,1");
  const json& t = j["data"]["time"];
  EXPECT_NEAR(t["max_jitter_s"].get<double>(), 1e-4, 1e-9);
  EXPECT_NEAR(t["max_jitter_pct"].get<double>(), 0.5, 1e-4);
  EXPECT_EQ(t["max_jitter_line"], 4);  // the row after the header's line 1 whose interval is 20.1 ms
  EXPECT_EQ(t["jitter_tolerance_pct"], 1.0);
  EXPECT_FALSE(t["resampled"].get<bool>());
  EXPECT_NEAR(j["data"]["ts"].get<double>(), 0.02, 1e-9);
  const auto text = run_cli("identify --data " + p + " --input u_heave --output yaw_rad --model arx --orders 3,2,1");
  EXPECT_NE(text.out.find("largest jitter 0.0001 s (0.5 % of it, line 4); tolerance 1 %"), std::string::npos) << text.out;
  // A tolerance below it refuses the record.
  const auto tight = run_cli("identify --data " + p + " --input u_heave --output yaw_rad --model arx --orders 3,2,1 --jitter-tol 0.004");
  EXPECT_EQ(tight.exit_code, 2);
  EXPECT_NE(tight.err.find(p + ":4: column 't': sample interval 0.0201 s differs from the median"), std::string::npos) << tight.err;
}

TEST(IdentifyCli, JitterBeyondTheToleranceIsRefusedNamingTheRowOrResampled) {
  // One time stamp 5 ms late (25 % of the interval), on data line 101 (file line 102).
  const std::string p = rewrite_times("late.csv", "", [](double t, std::size_t k) { return k == 100 ? t + 0.005 : t; });
  const auto r = run_cli("identify --data " + p + " --input u_heave --output yaw_rad --model arx --orders 3,2,1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(p + ":102: column 't': sample interval 0.025 s differs from the median, 0.02 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--resample"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const json j = identify_json(p, "--model arx --orders 3,2,1 --resample");
  EXPECT_TRUE(j["data"]["time"]["resampled"].get<bool>());
  EXPECT_EQ(j["data"]["time"]["resample_method"], "linear interpolation");
  EXPECT_NEAR(j["data"]["time"]["max_jitter_s"].get<double>(), 0.005, 1e-9);
  EXPECT_EQ(j["data"]["samples"], identify_json(record(1), "--model arx --orders 3,2,1")["data"]["samples"]);
  const auto text = run_cli("identify --data " + p + " --input u_heave --output yaw_rad --model arx --orders 3,2,1 --resample");
  EXPECT_NE(text.out.find("resampled onto a uniform grid by linear interpolation"), std::string::npos) << text.out;
}

TEST(IdentifyCli, AMillisecondTimeColumnIsCaughtAndReadWithTimeUnitMs) {
  const std::string ms = rewrite_times("ms.csv", "", [](double t, std::size_t) { return 1000.0 * t; });
  const json wrong = identify_json(ms, "--model armax --orders 3,2,2,1");
  ASSERT_FALSE(wrong["warnings"].empty());
  EXPECT_NE(wrong["warnings"][0].get<std::string>().find("median sample interval is 20 s"), std::string::npos) << wrong["warnings"];
  EXPECT_NE(wrong["warnings"][0].get<std::string>().find("--time-unit ms"), std::string::npos) << wrong["warnings"];
  const auto text = run_cli("identify --data " + ms + " --input u_heave --output yaw_rad --model arx --orders 3,2,1");
  EXPECT_NE(text.out.find("warning     " + ms + ": column 't'"), std::string::npos) << text.out;

  const json right = identify_json(ms, "--model armax --orders 3,2,2,1 --time-unit ms");
  const json ref = identify_json(record(1), "--model armax --orders 3,2,2,1");
  EXPECT_TRUE(right["warnings"].empty()) << right["warnings"];
  EXPECT_NEAR(right["model"]["ts"].get<double>(), 0.02, 1e-12);
  EXPECT_EQ(right["data"]["time"]["unit"], "ms");
  for (const char* poly : {"A", "B", "C"}) {
    ASSERT_EQ(right["model"][poly].size(), ref["model"][poly].size()) << poly;
    for (std::size_t i = 0; i < ref["model"][poly].size(); ++i)
      EXPECT_NEAR(right["model"][poly][i].get<double>(), ref["model"][poly][i].get<double>(), 1e-9) << poly << i;
  }
  const json& rc = right["model"]["continuous"], &fc = ref["model"]["continuous"];
  for (std::size_t i = 0; i < fc["den"].size(); ++i)
    EXPECT_NEAR(rc["den"][i].get<double>(), fc["den"][i].get<double>(), 1e-6 * std::abs(fc["den"][i].get<double>()) + 1e-12);
}

TEST(IdentifyCli, AMissingTimeColumnNamesTsAndTime) {
  const std::string p = tmp("notime.csv");
  std::ofstream(p) << "u,y\n1,2\n-1,3\n1,4\n-1,2\n";
  const auto r = run_cli("identify --data " + p + " --input u --output y --model arx --orders 1,1,1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(p + ":1: no time column 't'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--ts"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--time"), std::string::npos) << r.err;
}

// A first-order ARX record whose output drifts by a ramp (a sensor bias creeping): the mean
// leaves the ramp in the residuals, a straight line removes it.
TEST(IdentifyCli, WarnsWhenTheResidualVerdictDependsOnTheDetrend) {
  const std::string p = tmp("drift.csv");
  {
    std::mt19937_64 rng(2);
    std::normal_distribution<double> g(0.0, 0.05);
    std::ofstream o(p);
    o << "t,u,y\n";
    double y = 0.0, u_prev = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double u = (k / 7) % 3 == 0 ? -1.0 : 1.0;
      y = 0.8 * y + 0.5 * u_prev + g(rng);
      u_prev = u;
      o << 0.05 * k << "," << u << "," << y + 2.0 + 0.001 * k << "\n";
    }
  }
  const auto r = run_cli("identify --data " + p + " --input u --output y --model arx --orders 1,1,1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["data"]["detrend"], "mean");
  EXPECT_FALSE(j["resid"]["acf_pass"].get<bool>());
  bool linear_passes = false;
  for (const json& c : j["detrend_check"])
    if (c["detrend"] == "linear") linear_passes = c["acf_pass"].get<bool>() && c["ccf_pass"].get<bool>();
  EXPECT_TRUE(linear_passes) << j["detrend_check"];
  ASSERT_FALSE(j["warnings"].empty());
  const std::string w = j["warnings"][0];
  EXPECT_NE(w.find("with mean the model fails"), std::string::npos) << w;
  EXPECT_NE(w.find("with linear it passes both residual tests"), std::string::npos) << w;
  const auto text = run_cli("identify --data " + p + " --input u --output y --model arx --orders 1,1,1");
  EXPECT_NE(text.out.find("warning     the residual verdict depends on the detrend"), std::string::npos) << text.out;
  // With linear the verdict is the same for mean and none (both fail): one warning per differing choice.
  const json l = json::parse(run_cli("identify --data " + p + " --input u --output y --model arx --orders 1,1,1 --detrend linear --json").out);
  EXPECT_TRUE(l["resid"]["acf_pass"].get<bool>());
  EXPECT_EQ(l["warnings"].size(), 2u) << l["warnings"];
}

TEST(IdentifyCli, SeveralDataFilesTakeTheNewestWithAWarning) {
  // `--data logs/station-*.csv` with two logs in the folder: the shell passes both.
  namespace fs = std::filesystem;
  const std::string older = tmp("older.csv"), newer = tmp("newer.csv");
  fs::copy_file(record(2), older, fs::copy_options::overwrite_existing);
  fs::copy_file(record(1), newer, fs::copy_options::overwrite_existing);
  fs::last_write_time(older, fs::last_write_time(newer) - std::chrono::hours(1));
  const auto r = run_cli("identify --data " + older + " " + newer + " --input u_heave --output depth_m --model arx --orders 2,2,1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["data"]["file"], newer);
  EXPECT_NE(r.err.find("--data: 2 files given (a pattern matched several); using the newest, " + newer), std::string::npos) << r.err;
  const auto missing = run_cli("identify --data " + newer + " " + tmp("gone.csv") + " --input u_heave --output depth_m --model arx --orders 2,2,1");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find(tmp("gone.csv") + ": cannot open for reading"), std::string::npos) << missing.err;
}

TEST(IdentifyCli, AFileNameThatIsNotUtf8NeverFailsTheJson) {
  // An old file system's Latin-1 name: the JSON holds it with U+FFFD, not an internal error.
  const std::string latin1 = tmp("pool-\xE9.csv");
  const auto sim = run_cli("simulate --scenario open-loop --duration 20 --out '" + latin1 + "'");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto r = run_cli("identify --data '" + latin1 + "' --input u_heave --output depth_m --model arx --orders 2,1,1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["data"]["file"], tmp("pool-\xEF\xBF\xBD.csv"));
}

TEST(IdentifyCli, BadInputExitsTwoNamingTheCulprit) {
  auto expect_error = [](const std::string& args, const std::string& needle) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
    EXPECT_TRUE(r.out.empty());
  };
  expect_error(identify("--model armax --orders 3,2,2"), "--orders: armax takes na,nb,nc,nk");
  expect_error(identify("--model armax --orders 3,x,2,1"), "--orders: 'x' is not a non-negative whole number");
  expect_error(identify("--model bj --orders 1,1,1"), "unknown model type 'bj'");
  expect_error("identify --data " + record(1) + " --input u_heave --output nope --model arx --orders 2,2,1",
               record(1) + ":1: no column 'nope'");
  // u_yaw is 0 throughout a heave experiment.
  expect_error("identify --data " + record(1) + " --input u_yaw --output yaw_rad --model arx --orders 2,2,1",
               "input 'u_yaw' is constant: not persistently exciting");
  expect_error("identify --data " + tmp("absent.csv") + " --input u --output y --model arx --orders 2,2,1",
               tmp("absent.csv") + ": cannot open for reading");

  const std::string bad = tmp("bad.csv");
  std::ofstream(bad) << "t,u,y\n0,1,2\n0.1,2,3\n0.2,oops,4\n";
  expect_error("identify --data " + bad + " --input u --output y --model arx --orders 1,1,1",
               bad + ":4: column 'u' (field 2): 'oops' is not a number");
  const std::string few = tmp("few.csv");
  std::ofstream(few) << "t,u,y\n0,1,2\n0.1,-1,3\n0.2,1,4\n0.3,-1,2\n0.4,1,1\n";
  expect_error("identify --data " + few + " --input u --output y --model armax --orders 2,2,2,1",
               few + ": 5 samples are too few for armax [2 2 2 1]");
  const std::string jump = tmp("jump.csv");
  std::ofstream(jump) << "t,u,y\n0,1,2\n0.1,-1,3\n0.3,1,4\n0.4,-1,2\n";
  expect_error("identify --data " + jump + " --input u --output y --model arx --orders 1,1,1",
               jump + ":4: column 't': sample interval 0.2 s differs from the median, 0.1 s");
  expect_error("identify --data " + record(1) + " --input u_heave,u_yaw --output yaw_rad --model tf --orders 2,1",
               "--input: tf models take one input");
  expect_error(identify("--model arx --orders 1:2,1,1 --criterion validation"), "--criterion validation needs --validate");
  expect_error(identify("--model arx --orders 2,2,1 --detrend cubic"), "unknown detrend type 'cubic'");
  expect_error(identify("--model arx --orders 2,2,1 --time-unit min"), "unknown time unit 'min'");
  expect_error(identify("--model arx --orders 2,2,1 --jitter-tol 1.5"), "--jitter-tol: must be a fraction");
}

}  // namespace
}  // namespace microrov
