// The `microrov identify` CLI on simulator records: the keys of the CLI contract, the
// cross-validation, and bad input exiting 2 with a message naming the culprit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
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
               record(1) + ": no column 'nope'");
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
               jump + ":4: column 't': sample interval 0.2 s differs from the first, 0.1 s");
  expect_error("identify --data " + record(1) + " --input u_heave,u_yaw --output yaw_rad --model tf --orders 2,1",
               "--input: tf models take one input");
  expect_error(identify("--model arx --orders 1:2,1,1 --criterion validation"), "--criterion validation needs --validate");
  expect_error(identify("--model arx --orders 2,2,1 --detrend cubic"), "unknown detrend type 'cubic'");
}

}  // namespace
}  // namespace microrov
