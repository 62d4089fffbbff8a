// The `microrov tune` and `microrov design` CLI contract.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;

TEST(TuneCli, JsonHasRunsBestStatsAndSettings) {
  const auto r = run_cli("tune --axis yaw --algorithm mpa --agents 12 --iterations 10 --runs 3 --seed 7 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["runs"][0]["seed"], 7);
  EXPECT_EQ(j["runs"][2]["seed"], 9);
  EXPECT_EQ(j["runs"][0]["evaluations"], 2 * 12 * 10);
  for (const auto& run : j["runs"]) {
    EXPECT_GE(run["kp"].get<double>(), 50.0);
    EXPECT_LE(run["ki"].get<double>(), 300.0);
  }
  EXPECT_TRUE(j["best"].contains("on_bound"));
  EXPECT_LE(j["best"]["cost"].get<double>(), j["stats"]["mean"].get<double>());
  EXPECT_EQ(j["settings"]["bounds"][0], 50.0);
  EXPECT_EQ(j["settings"]["algorithm"], "mpa");
  // Reproducible from the seed.
  const auto again = run_cli("tune --axis yaw --algorithm mpa --agents 12 --iterations 10 --runs 3 --seed 7 --json");
  EXPECT_EQ(json::parse(again.out)["runs"], j["runs"]);
}

TEST(TuneCli, PeersAndBadInput) {
  EXPECT_EQ(run_cli("tune --axis heave --algorithm pso --agents 10 --iterations 5 --runs 1").exit_code, 0);
  auto r = run_cli("tune --algorithm nelder");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--algorithm: 'nelder'"), std::string::npos);
  r = run_cli("tune --bounds 300,20");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bounds"), std::string::npos);
  r = run_cli("tune --cost itse2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--cost"), std::string::npos);
  r = run_cli("tune --axis roll");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--axis: 'roll'"), std::string::npos);
}

TEST(TuneCli, AllAlgorithmsAndExplicitPlant) {
  const auto r = run_cli("tune --algorithm all --num '0.01068' --den '1 1.563 0.3512' --agents 10 --iterations 5 --runs 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["algorithms"].size(), 8u);
  EXPECT_EQ(j["algorithms"][0]["algorithm"], "mpa");
  EXPECT_EQ(j["settings"]["model"], "custom");
  EXPECT_EQ(run_cli("tune --model nothing.json --runs 1").exit_code, 2);
}

TEST(DesignCli, MprlGivesGainsVerdictsAndContours) {
  const auto r = run_cli("design --method mprl --axis yaw --grid 20 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_GT(j["gains"]["kp"].get<double>(), 0.0);
  EXPECT_EQ(j["grid"].size(), 400u);
  EXPECT_EQ(j["contours"].size(), 3u);
  EXPECT_TRUE(j["verdict"].contains("overshoot"));
  EXPECT_EQ(j["specs"]["max_overshoot_pct"], 20.0);
  EXPECT_EQ(run_cli("design --method ziegler").exit_code, 2);
}

}  // namespace
}  // namespace microrov
