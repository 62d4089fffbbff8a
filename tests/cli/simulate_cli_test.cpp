// The `microrov simulate` CLI: records written with their sidecar, bad input exits 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace microrov {
namespace {

using nlohmann::json;
using testing::run_cli;
using testing::slurp;

std::string tmp(const std::string& name) { return ::testing::TempDir() + "simulate_cli_" + std::to_string(::getpid()) + "_" + name; }

TEST(SimulateCli, ScenarioOneWritesTelemetryAndSidecar) {
  const std::string out = tmp("s1.csv");
  const auto r = run_cli("simulate --scenario 1 --seed 5 --duration 20 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp(out);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,depth_m,yaw_rad,depth_sp_m,yaw_sp_rad,u_heave,u_yaw,yaw_rate_rad_s,depth_true_m,yaw_true_rad,"
            "heave_velocity_true_m_s,yaw_rate_true_rad_s,thrust_vertical_n,thrust_left_n,thrust_right_n");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1001);  // header + 50 Hz for 20 s
  const json meta = json::parse(slurp(out + ".json"));
  EXPECT_EQ(meta["seed"], 5);
  EXPECT_EQ(meta["scenario"], 1);
  EXPECT_EQ(meta["config"], "<built-in microrov.toml>");
  EXPECT_DOUBLE_EQ(meta["parameters"]["rigid_body.mass_kg"].get<double>(), 1.68);
  EXPECT_EQ(meta["heave_pi"]["kp"], 400.0);
  // Same seed, same record.
  const std::string again = tmp("s1b.csv");
  ASSERT_EQ(run_cli("simulate --scenario 1 --seed 5 --duration 20 --out " + again).exit_code, 0);
  EXPECT_EQ(slurp(again), csv);
}

TEST(SimulateCli, OpenLoopYawAndPaperPlant) {
  const std::string out = tmp("ol.csv");
  const auto r = run_cli("simulate --scenario open-loop --axis yaw --duration 30 --plant paper --json --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["rows"], 1501);
  EXPECT_EQ(j["metadata"]["axis"], "yaw");
  EXPECT_EQ(j["metadata"]["plant"], "paper");
}

TEST(SimulateCli, ConfigOverridesAndErrors) {
  const std::string cfg = tmp("v.toml");
  std::ofstream(cfg) << "[sensors.depth]\nenabled = false\n[rigid_body]\nmass_kg = 2.0\n";
  const std::string out = tmp("c.csv");
  ASSERT_EQ(run_cli("simulate --scenario 2 --duration 5 --config " + cfg + " --out " + out).exit_code, 0);
  EXPECT_DOUBLE_EQ(json::parse(slurp(out + ".json"))["parameters"]["rigid_body.mass_kg"].get<double>(), 2.0);

  std::ofstream(cfg) << "[heave]\nlinear_drag_n_s_per_m = -1\n";
  auto r = run_cli("simulate --scenario 1 --config " + cfg + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(cfg + ":2: key 'heave.linear_drag_n_s_per_m' must not be negative"), std::string::npos) << r.err;

  r = run_cli("simulate --scenario 7 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--scenario: '7'"), std::string::npos);
  r = run_cli("simulate --scenario 1 --out /nonexistent-dir/x.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent-dir/x.csv"), std::string::npos);
  r = run_cli("simulate --scenario 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos);
}

TEST(SimulateCli, AVehicleThatCannotFlyIsNamedAndNothingIsWritten) {
  const std::string out = tmp("refused.csv");
  std::remove(out.c_str());
  // A drag no vehicle has: the simulation blows up within a step; no CSV of empty fields.
  const std::string wild = tmp("wild.toml");
  std::ofstream(wild) << "[heave]\nquadratic_drag_n_s2_per_m2 = 1e300\n";
  auto r = run_cli("simulate --scenario 1 --duration 5 --config " + wild + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "microrov: " + wild + ": the simulation diverged: depth_m is NaN at t = 0.02 s; nothing written (check the "
                   "vehicle's parameters and the gains)\n");
  EXPECT_FALSE(std::ifstream(out).good());
  // A vehicle that cannot trim: the message names its file.
  const std::string heavy = tmp("buoyant.toml");
  std::ofstream(heavy) << "[heave]\nnet_buoyancy_n = 100\n";
  r = run_cli("simulate --scenario 1 --config " + heavy + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "microrov: " + heavy + ": trim: the vertical thruster cannot hold this depth\n");
  // A directory given as the vehicle is refused, not read as the built-in one.
  r = run_cli("simulate --scenario 1 --config " + ::testing::TempDir() + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "microrov: " + ::testing::TempDir() + ": is a directory, not a file\n");
  EXPECT_FALSE(std::ifstream(out).good());
}

}  // namespace
}  // namespace microrov
