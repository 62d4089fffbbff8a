#include "microrov/vehicle/config.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace microrov::vehicle {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_config(text, "my.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, BuiltInIsThePaperVehicle) {
  const VehicleParams& p = default_params();
  EXPECT_DOUBLE_EQ(p.mass_kg, 1.68);        // Table 1
  EXPECT_DOUBLE_EQ(p.added_mass_kg, 0.34);  // Table 1, equivalent water
  EXPECT_DOUBLE_EQ(p.thruster_arm_m, 0.11);
  EXPECT_GE(p.yaw_inertia_kg_m2, 0.019);
  EXPECT_LE(p.yaw_inertia_kg_m2, 0.02);
  EXPECT_LE(p.internal_step_s, 1e-3);
  EXPECT_DOUBLE_EQ(p.control_rate_hz, 50.0);
}

TEST(Config, PartialFileOverridesOnlyItsKeys) {
  const VehicleParams p = parse_config("[rigid_body]\nmass_kg = 2.5\n[sensors.depth]\nenabled = false\n", "my.toml");
  EXPECT_DOUBLE_EQ(p.mass_kg, 2.5);
  EXPECT_FALSE(p.depth_sensor.enabled);
  EXPECT_DOUBLE_EQ(p.added_mass_kg, default_params().added_mass_kg);
}

TEST(Config, IntegersAreAcceptedAsNumbers) {
  EXPECT_DOUBLE_EQ(parse_config("[rigid_body]\nmass_kg = 2\n", "my.toml").mass_kg, 2.0);
}

TEST(Config, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("[rigid_body]\nmass_g = 1680\n"),
            "my.toml:2: unknown key 'rigid_body.mass_g' (units are part of the key names; see data/vehicle/microrov.toml)");
  EXPECT_EQ(error_of("[rigid_body]\n\nmass_kg = -1.0\n"), "my.toml:3: key 'rigid_body.mass_kg' must be positive (got -1)");
  EXPECT_EQ(error_of("[heave]\nlinear_drag_n_s_per_m = nan\n"), "my.toml:2: key 'heave.linear_drag_n_s_per_m' must be finite");
  EXPECT_EQ(error_of("[rigid_body]\nmass_kg = \"heavy\"\n"), "my.toml:2: key 'rigid_body.mass_kg' must be a number");
  EXPECT_EQ(error_of("[sensors.gyro]\nenabled = 1\n"), "my.toml:2: key 'sensors.gyro.enabled' must be true or false");
  EXPECT_NE(error_of("[rigid_body\nmass_kg = 1\n").find("my.toml:1:"), std::string::npos);
  EXPECT_NE(error_of("[simulation]\ninternal_step_s = 0.0007\n").find("simulation.control_rate_hz"), std::string::npos);
}

// RK4 must resolve the fastest time constant (the thruster lag, 0.05 s): steps up to half of it.
TEST(Config, InternalStepIsBoundedByTheFastestTimeConstant) {
  EXPECT_DOUBLE_EQ(parse_config("[simulation]\ninternal_step_s = 0.02\n", "my.toml").internal_step_s, 0.02);
  EXPECT_EQ(error_of("[simulation]\ninternal_step_s = 0.04\ncontrol_rate_hz = 25\n"),
            "my.toml: key 'simulation.internal_step_s' must be at most half the fastest time constant of the model "
            "(0.025 s here) for RK4 to resolve it");
  EXPECT_NE(error_of("[thrusters.rear]\ntime_constant_s = 0.01\n[simulation]\ninternal_step_s = 0.01\ncontrol_rate_hz = 100\n")
                .find("(0.005 s here)"),
            std::string::npos);
  EXPECT_EQ(error_of("[thrusters.rear]\ntime_constant_s = 0.01\n[simulation]\ninternal_step_s = 0.005\ncontrol_rate_hz = 100\n"), "");
}

// ... and from below: a step of 1e-9 s (a whole number of them per control period) would take
// 2e7 RK4 steps per control period, and a simulation would never end.
TEST(Config, InternalStepHasAFloor) {
  EXPECT_EQ(error_of("[simulation]\ninternal_step_s = 1e-9\n"), "my.toml: key 'simulation.internal_step_s' must be at least 1e-05 s (got 1e-09)");
  EXPECT_EQ(error_of("[simulation]\ninternal_step_s = 1e-5\n"), "");
}

TEST(Config, MissingFileIsNamed) {
  try {
    load_config("/nonexistent/vehicle.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/vehicle.toml: cannot open for reading");
  }
  // A directory opens for reading: it must not be taken as an empty file (the built-in vehicle).
  const std::string dir = ::testing::TempDir();
  try {
    load_config(dir);
    FAIL() << "a directory was read as a vehicle";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a file");
  }
}

TEST(Config, FlattenListsEveryKey) {
  const auto m = flatten(default_params());
  EXPECT_DOUBLE_EQ(m.at("rigid_body.mass_kg"), 1.68);
  EXPECT_DOUBLE_EQ(m.at("sensors.depth.enabled"), 1.0);
  EXPECT_GE(m.size(), 30u);
}

}  // namespace
}  // namespace microrov::vehicle
