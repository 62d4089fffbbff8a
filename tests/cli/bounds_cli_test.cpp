// Spans of time, rates and counts on the command line: a non-finite value or one beyond the
// stated maximum is refused naming the option, instead of running for ever (or for the default).
#include <gtest/gtest.h>

#include "run_cli.hpp"

namespace microrov::testing {
namespace {

TEST(Bounds, DurationsAreFiniteAndBounded) {
  const std::string out = scratch_dir("microrov_bounds_") + "x.csv";
  expect_bad_input("station --sim --duration nan", "--duration: nan is not a finite number");
  expect_bad_input("station --sim --duration 1e308", "--duration: 1e+308 s is outside 0 .. 604800 s");
  expect_bad_input("station --sim --duration -1", "--duration: -1 s is outside 0 .. 604800 s");
  expect_bad_input("station --sim --duration 1 --speed 1e-9", "--speed: 1e-09 is neither 0 (as fast as the host allows) nor within 0.01 .. 1000");
  expect_bad_input("station --sim --duration 1 --speed nan", "--speed: nan is neither 0");
  expect_bad_input("simulate --scenario 1 --out " + out + " --duration nan", "--duration: nan is not a finite number");
  expect_bad_input("simulate --scenario 1 --out " + out + " --duration 1e308", "--duration: 1e+308 s is outside 0 .. 86400 s");
  expect_bad_input("fil --scenario 1 --out " + out + " --duration inf", "--duration: inf is not a finite number");
  expect_bad_input("fil --scenario 1 --out " + out + " --duration 1e9", "--duration: 1e+09 s is outside 0 .. 86400 s");
  expect_bad_input("survey " + out + " --settle 1e99", "--settle: 1e+99 s is outside 0 .. 86400 s");
  expect_bad_input("survey " + out + " --bin 1e-300", "--bin: 1e-300 m is outside 0.001 .. 30 m");
  expect_bad_input("analyze --num 1 --den 1,1 --horizon 1e9", "--horizon: 1e+09 s is outside 0 .. 3600 s");
  expect_bad_input("reproduce --out " + out + " --horizon inf", "--horizon: inf is not a finite number");
  expect_bad_input("reproduce --out " + out + " --horizon 1e5", "--horizon: 100000 s is outside 0 .. 3600 s");
  expect_bad_input("tune --axis heave --horizon 1e7", "--horizon: 1e+07 s is outside 0 .. 3600 s");
  expect_bad_input("tune --axis heave --dt 1e-9", "--dt: 1e-09 s is 3e+10 steps of the 30 s horizon; at most 1e+06");
  const std::string tiny = write_text(scratch_dir("microrov_bounds_"), "tiny.toml", "[simulation]\ninternal_step_s = 1e-9\n");
  expect_bad_input("simulate --scenario 1 --out " + out + " --config " + tiny,
                   tiny + ": key 'simulation.internal_step_s' must be at least 1e-05 s (got 1e-09)");
}

TEST(Bounds, CountsAreBounded) {
  expect_bad_input("tune --axis heave --agents 100000", "--agents: 100000 is outside 8 .. 10000");
  expect_bad_input("tune --axis heave --iterations 4000000000", "--iterations: 4e+09 is outside 1 .. 10000");
  expect_bad_input("tune --axis heave --runs 20000", "--runs: 20000 is outside 1 .. 10000");
  const std::string out = scratch_dir("microrov_bounds_") + "r";
  expect_bad_input("reproduce --out " + out + " --runs 1000000", "--runs: 1e+06 is outside 1 .. 10000");
  expect_bad_input("reproduce --out " + out + " --mprl-steps 100000", "--mprl-steps: 100000 is outside 5 .. 400");
  expect_bad_input("reproduce --out " + out + " --decimate 1e6", "--decimate");
  expect_bad_input("reproduce --out " + out + " --ensemble 2000000", "--ensemble: 2e+06 is outside 0 .. 1e+06");
  expect_bad_input("robust --ensemble 2 --threads 100000", "--threads: 100000 is outside 0 .. 1024");
  const std::string csv = write_text(scratch_dir("microrov_bounds_"), "id.csv", "t,u,y\n0,0,0\n0.1,1,0\n0.2,1,1\n");
  expect_bad_input("identify --data " + csv + " --model arx --orders 1,1,1 --input u --output y --max-iterations 2000000000", "--max-iterations: 2e+09 is outside 0 .. 10000");
  expect_bad_input("identify --data " + csv + " --model arx --orders 1,1,1 --input u --output y --max-lag 100000", "--max-lag: 100000 is outside 1 .. 10000");
}

// What the station would send the vehicle: refused before the link opens, naming the option.
TEST(Bounds, CommandsTheVehicleWouldRefuseAreRefusedFirst) {
  const std::string dir = scratch_dir("microrov_bounds_cmd_");
  const std::string out = dir + "x.csv";
  expect_bad_input("station --sim --depth 1e30 --duration 1", "--depth: depth 1e+30 m is outside 0 .. 30 m");
  expect_bad_input("fil --scenario 1 --out " + out + " --heave-pi 5000,1", "--heave-pi: HV_KP = 5000 is outside its range 0 .. 2000");
  expect_bad_input("fil --scenario 1 --out " + out + " --yaw-pi 270,1e39", "--yaw-pi: YAW_KI = 1e+39 is outside its range 0 .. 1000");
  const std::string gains = write_text(dir, "g.json", R"({"axis": "yaw", "gains": {"kp": 3000, "ki": 1}})");
  expect_bad_input("station --sim --duration 1 --gains " + gains, "--gains: " + gains + ": key 'gains.kp': YAW_KP = 3000 is outside its range 0 .. 2000");
  const std::string mission = write_text(dir, "m.toml", "[[step]]\naction = \"setpoint\"\nyaw = 90\n");
  expect_bad_input("station --sim --mission " + mission, mission + ":3: 'yaw': yaw 90 rad is outside");
}

}  // namespace
}  // namespace microrov::testing
