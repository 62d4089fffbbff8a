#include "microrov/vehicle/dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "microrov/vehicle/config.hpp"

namespace microrov::vehicle {
namespace {

ThrusterParams thruster() {
  ThrusterParams t;
  t.gain_forward_n_per_unit = 0.02;
  t.gain_reverse_n_per_unit = 0.015;
  t.dead_band_units = 5.0;
  t.max_command_units = 100.0;
  t.time_constant_s = 0.1;
  return t;
}

TEST(Thruster, DeadBandAsymmetryAndSaturation) {
  const ThrusterParams t = thruster();
  EXPECT_EQ(static_thrust(t, 4.9), 0.0);
  EXPECT_EQ(static_thrust(t, -5.0), 0.0);
  EXPECT_DOUBLE_EQ(static_thrust(t, 15.0), 0.02 * 10.0);
  EXPECT_DOUBLE_EQ(static_thrust(t, -15.0), -0.015 * 10.0);
  EXPECT_DOUBLE_EQ(static_thrust(t, 1e6), 0.02 * 95.0);
  EXPECT_DOUBLE_EQ(static_thrust(t, -1e6), -0.015 * 95.0);
  for (double f : {0.5, -0.7, 1.2})
    EXPECT_NEAR(static_thrust(t, command_for_thrust(t, f)), f, 1e-12);
}

TEST(Mixing, DifferentialCommandIsTheYawInput) {
  const Commands c = mix(30.0, 7.0, 2.0);
  EXPECT_EQ(c.vertical, 30.0);
  EXPECT_EQ(c.left, 9.0);
  EXPECT_EQ(c.right, -5.0);
}

TEST(Dynamics, TrimIsAnEquilibrium) {
  const VehicleParams& p = default_params();
  for (double z0 : {0.5, 1.0, 3.0}) {
    const Trim t = trim(p, z0);
    const State d = derivative(p, t.state, mix(t.u_heave, t.u_yaw));
    EXPECT_NEAR(d.w, 0.0, 1e-12);
    EXPECT_NEAR(d.r, 0.0, 1e-12);
    EXPECT_NEAR(d.thrust_vertical, 0.0, 1e-9);
    EXPECT_NEAR(d.z, 0.0, 1e-15);
    const Trim h = trim_holding_yaw(p, z0, 0.3);
    const State dh = derivative(p, h.state, mix(h.u_heave, h.u_yaw));
    EXPECT_NEAR(dh.r, 0.0, 1e-9);
    EXPECT_NEAR(dh.thrust_left, 0.0, 1e-9);
    EXPECT_NEAR(dh.thrust_right, 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(h.state.psi, 0.3);
  }
  EXPECT_THROW(trim(p, 1e6), std::invalid_argument);
}

TEST(Dynamics, VerticalThrustSpinsTheVehicle) {
  // The coupling of the paper: thrust in heave alone makes the yaw accelerate.
  const VehicleParams& p = default_params();
  State x;
  x.z = 1.0;
  x.tether = 1.0;
  x.thrust_vertical = 1.0;
  x.w = 0.1;
  const State d = derivative(p, x, mix(0.0, 0.0));
  EXPECT_NE(d.r, 0.0);
  // ...and yaw alone does not move heave.
  State y;
  y.z = 1.0;
  y.tether = 1.0;
  y.thrust_vertical = p.tether_depth_stiffness_n_per_m + p.net_buoyancy_n;
  y.thrust_left = 0.2;
  y.thrust_right = -0.2;
  y.r = 0.5;
  EXPECT_NEAR(derivative(p, y, mix(0.0, 0.0)).w, 0.0, 1e-12);
}

TEST(Dynamics, SurfaceStopsTheAscent) {
  State x;
  x.z = -0.01;
  x.w = -0.2;
  apply_surface(x);
  EXPECT_EQ(x.z, 0.0);
  EXPECT_EQ(x.w, 0.0);
}

}  // namespace
}  // namespace microrov::vehicle

namespace microrov::vehicle {
namespace {

// Surge: the rear pair's common mode against the frame's drag and the paid-out tether's; the
// track follows the heading.
TEST(Dynamics, SurgeIsTheCommonModeThrustAgainstDragAndTheTrackFollowsTheHeading) {
  const VehicleParams& p = default_params();
  State x = trim(p, 1.0).state;
  x.u = 0.2;
  x.psi = 0.6;
  x.north = 3.0;
  x.east = -4.0;  // 5 m out, 1 m down: 6 m of tether
  x.thrust_left = 0.15;
  x.thrust_right = 0.25;
  const State d = derivative(p, x, mix(0.0, 0.0));
  const double drag = p.surge_linear_drag_n_s_per_m * 0.2 +
                      (p.surge_quadratic_drag_n_s2_per_m2 + p.tether_surge_drag_n_s2_per_m3 * 6.0) * 0.04;
  EXPECT_NEAR(d.u, (0.4 - drag) / (p.mass_kg + p.surge_added_mass_kg), 1e-12);
  EXPECT_NEAR(d.north, 0.2 * std::cos(0.6), 1e-15);
  EXPECT_NEAR(d.east, 0.2 * std::sin(0.6), 1e-15);
  // A yaw-holding trim has no common mode: no surge.
  const Trim h = trim_holding_yaw(p, 1.0, 0.3);
  EXPECT_NEAR(derivative(p, h.state, mix(h.u_heave, h.u_yaw)).u, 0.0, 1e-12);
}

}  // namespace
}  // namespace microrov::vehicle
