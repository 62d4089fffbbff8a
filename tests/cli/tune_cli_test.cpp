// The `microrov tune` and `microrov design` CLI contract.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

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

// A model knows its loop: a built-in's, or an identified model's output column. --axis of the
// other loop is refused (the model, its loop and the way out), --force-axis overrides, and
// without --axis the model's loop is taken.
TEST(TuneCli, AModelOfTheOtherLoopIsRefusedUnlessForced) {
  const std::string fast = " --agents 8 --iterations 2 --runs 1";
  auto r = run_cli("tune --model paper:yaw --axis heave" + fast);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--model paper:yaw is a yaw model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("but --axis is heave: give --axis yaw, or --force-axis"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  r = run_cli("tune --model paper:yaw --axis heave --force-axis --json" + fast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["settings"]["axis"], "heave");
  r = run_cli("tune --model paper:coupled-tf --json" + fast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["settings"]["axis"], "yaw");
  EXPECT_EQ(json::parse(r.out)["settings"]["bounds"][0], 50.0);
  EXPECT_EQ(run_cli("tune --model paper:heave --axis heave" + fast).exit_code, 0);

  // An identified model: its data.output says the loop.
  const std::string dir = ::testing::TempDir() + "microrov-tune-axis-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/yaw-id.json") << R"({"data": {"file": "log.csv", "input": ["u_yaw"], "output": "yaw_rad"},
    "model": {"continuous": {"num": [0.01068], "den": [1, 1.563, 0.3512], "iodelay": 0}}})";
  r = run_cli("tune --model " + dir + "/yaw-id.json --axis heave" + fast);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("yaw-id.json is a yaw model (its output is yaw_rad (data.output)) but --axis is heave"), std::string::npos) << r.err;
  r = run_cli("tune --model " + dir + "/yaw-id.json --json" + fast);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["settings"]["axis"], "yaw");

  // design squares them the same way.
  r = run_cli("design --model paper:heave --axis yaw --grid 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--model paper:heave is a heave model"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("design --model paper:heave --axis yaw --force-axis --grid 5").exit_code, 0);
  std::filesystem::remove_all(dir);
}

TEST(DesignCli, MprlGivesGainsVerdictsAndContours) {
  const auto r = run_cli("design --method mprl --axis yaw --grid 20 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_GT(j["gains"]["kp"].get<double>(), 0.0);
  EXPECT_EQ(j["grid"].size(), 400u);
  EXPECT_EQ(j["contours"].size(), 3u);
  EXPECT_TRUE(j["verdict"].contains("overshoot"));
  EXPECT_EQ(j["specs"]["max_overshoot_pct"]["value"], 20.0);
  EXPECT_EQ(j["specs"]["max_overshoot_pct"]["source"], "paper yaw defaults (Section 5)");
  EXPECT_EQ(j["specs"]["min_gain_margin_db"]["value"], "inf");
  EXPECT_EQ(run_cli("design --method ziegler").exit_code, 2);
}

TEST(DesignCli, SpecsFromOptionsAndFilesDecideTheGains) {
  // A builder's own specs on the paper's heave model: slower but with less overshoot and a phase
  // margin, checked on the chosen gains.
  const auto r = run_cli("design --axis heave --grid 30 --tp 8 --ts 15 --os 2 --pm 65 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["specs"]["max_overshoot_pct"]["value"], 2.0);
  EXPECT_EQ(j["specs"]["max_overshoot_pct"]["source"], "--os");
  EXPECT_EQ(j["specs"]["max_peak_time_s"]["source"], "--tp");
  EXPECT_EQ(j["specs"]["min_phase_margin_deg"]["value"], 65.0);
  ASSERT_TRUE(j["feasible"].get<bool>());
  EXPECT_LE(j["performance"]["overshoot_pct"].get<double>(), 2.0);
  EXPECT_LE(j["performance"]["settling_time"].get<double>(), 15.0);
  EXPECT_GE(j["performance"]["phase_margin_deg"].get<double>(), 65.0);
  EXPECT_TRUE(j["verdict"]["phase_margin"].get<bool>());
  const json paper = json::parse(run_cli("design --axis heave --grid 30 --json").out);
  EXPECT_NE(j["gains"], paper["gains"]) << "the specs must change the design";

  const std::string dir = ::testing::TempDir();
  const std::string file = dir + "/specs.toml";
  std::FILE* f = std::fopen(file.c_str(), "w");
  std::fputs("# a slower vehicle\n[specs]\nmax_overshoot_pct = 2\nmin_gain_margin_db = 12.5\n", f);
  std::fclose(f);
  const auto rf = run_cli("design --axis heave --grid 30 --specs " + file + " --tp 8 --ts 15 --json");
  ASSERT_EQ(rf.exit_code, 0) << rf.err;
  const json jf = json::parse(rf.out);
  EXPECT_EQ(jf["specs"]["max_overshoot_pct"]["source"], file);
  EXPECT_EQ(jf["specs"]["min_gain_margin_db"]["value"], 12.5);
  EXPECT_EQ(jf["specs"]["max_settling_time_s"]["source"], "--ts");
  EXPECT_LE(jf["performance"]["overshoot_pct"].get<double>(), 2.0);

  const std::string bad = dir + "/bad_specs.toml";
  f = std::fopen(bad.c_str(), "w");
  std::fputs("max_overshoot_pct = 5\nmax_rise_time_s = 1\n", f);
  std::fclose(f);
  const auto rb = run_cli("design --axis heave --specs " + bad);
  EXPECT_EQ(rb.exit_code, 2);
  EXPECT_NE(rb.err.find("bad_specs.toml:2: unknown key 'max_rise_time_s'"), std::string::npos) << rb.err;
  const auto rn = run_cli("design --axis heave --os -3");
  EXPECT_EQ(rn.exit_code, 2);
  EXPECT_NE(rn.err.find("--os: must be a positive number"), std::string::npos) << rn.err;
  const auto rm = run_cli("design --axis heave --specs " + dir + "/none.toml");
  EXPECT_EQ(rm.exit_code, 2);
  EXPECT_NE(rm.err.find("none.toml: cannot open for reading"), std::string::npos) << rm.err;
  // A directory is named, not read as a file without specs (the paper's defaults).
  const auto rd = run_cli("design --axis heave --specs " + dir);
  EXPECT_EQ(rd.exit_code, 2);
  EXPECT_EQ(rd.err, "microrov: " + dir + ": is a directory, not a file\n");
}

}  // namespace
}  // namespace microrov
