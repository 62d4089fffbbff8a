// `microrov tune --cost`: the engineered cost is the default and says its terms and weights; the
// paper's `--cost itae` still puts the heave kp on Table 3's bound.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;

const std::string budget = " --agents 30 --iterations 30 --runs 1 --json";

TEST(TuneCostCli, EngineeredIsTheDefaultAndSaysItsTermsAndWeights) {
  const auto r = run_cli("tune --axis yaw --bounds 1,2000 --runs 2 --json");  // yaw has a local optimum near (281, 43): the full budget
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["settings"]["cost"], "engineered");
  const json& e = j["engineered"];
  EXPECT_DOUBLE_EQ(e["command_limit"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(e["step"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(e["weights"]["specs"].get<double>(), 1e3);
  EXPECT_DOUBLE_EQ(e["specs"]["tp_s"].get<double>(), 3.0);
  EXPECT_NEAR(e["best_terms"]["total"].get<double>(), j["best"]["cost"].get<double>(), 1e-9);
  EXPECT_FALSE(j["best"]["on_bound"].get<bool>());
  EXPECT_NEAR(j["best"]["kp"].get<double>(), 141.0, 5.0);
  // The text says the same.
  const auto t = run_cli("tune --axis yaw --bounds 1,2000 --agents 30 --iterations 30 --runs 1");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("engineered cost: ITAE of a 0.5 step through |u| <= 300"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("best terms: itae"), std::string::npos) << t.out;
}

TEST(TuneCostCli, ItaeIsThePapersAndPutsHeaveKpOnTheBound) {
  const auto r = run_cli("tune --axis heave --cost itae" + budget);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["settings"]["cost"], "itae");
  EXPECT_FALSE(j.contains("engineered"));
  EXPECT_NEAR(j["best"]["kp"].get<double>(), 400.0, 1e-6);
  EXPECT_TRUE(j["best"]["on_bound"].get<bool>());
  // The text names the active bound.
  const auto t = run_cli("tune --axis heave --cost itae --agents 30 --iterations 30 --runs 1");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("(kp on the upper bound 400: a wider --bounds may do better)"), std::string::npos) << t.out;
}

TEST(TuneCostCli, AUserPlantTunesInsideTheBox) {
  const auto r = run_cli("tune --num 0.002 --den '1 0.8 0.2'" + budget);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["best"]["on_bound"].get<bool>());
  EXPECT_NEAR(j["best"]["kp"].get<double>(), 336.2, 3.0);
  EXPECT_NEAR(j["best"]["ki"].get<double>(), 73.9, 2.0);
  const auto t = run_cli("tune --num 0.002 --den '1 0.8 0.2' --agents 30 --iterations 30 --runs 1");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("(interior optimum)"), std::string::npos) << t.out;
  EXPECT_EQ(run_cli("tune --cost engineer --runs 1").exit_code, 2);
}

}  // namespace
}  // namespace microrov
