// The vehicle as parameters plus one dynamics function (Fossen's style): the coupled heave-yaw
// equations of the paper (eqs 1-13) with the tether and the thrusters. Integration, sensors and
// scenarios live outside.
#pragma once

#include "microrov/vehicle/params.hpp"

namespace microrov::vehicle {

struct State {
  double z = 0.0;        // depth, m (positive down)
  double w = 0.0;        // heave velocity, m/s
  double psi = 0.0;      // yaw, rad, not wrapped: the tether twist follows it
  double r = 0.0;        // yaw rate, rad/s
  double tether = 0.0;   // depth as the hanging tether sees it (lagged), m
  double thrust_vertical = 0.0;  // N, after the thruster lag (positive pushes down)
  double thrust_left = 0.0;      // N, rear left (positive forward)
  double thrust_right = 0.0;     // N, rear right
  // Surge and the planar track (decoupled from heave and yaw in this model; docs/vehicle-model.md).
  double u = 0.0;      // surge velocity, m/s (body x, forward)
  double north = 0.0;  // m from the launch point
  double east = 0.0;   // m
};

// Commands to each thruster in the paper's input units.
struct Commands {
  double vertical = 0.0;
  double left = 0.0;
  double right = 0.0;
};

// The paper's two control inputs mixed onto the thrusters: u_heave to the vertical thruster;
// u_yaw is the differential command F_diff (left = surge + u_yaw, right = surge - u_yaw, so the
// yaw torque is 2 l F_diff as in eq 10).
Commands mix(double u_heave, double u_yaw, double u_surge = 0.0);

// Steady thrust of one thruster for a command: saturation, dead band, asymmetric gains.
double static_thrust(const ThrusterParams& t, double command);

// Inverse of static_thrust for a thrust inside the thruster's range (the command that holds it).
double command_for_thrust(const ThrusterParams& t, double thrust);

// dx/dt.
State derivative(const VehicleParams& p, const State& x, const Commands& u);

// Depth at which the vehicle floats freely is the surface: the state is kept at z >= 0.
void apply_surface(State& x);

// An equilibrium and the commands that hold it.
struct Trim {
  State state;
  double u_heave = 0.0;
  double u_yaw = 0.0;
};

// Equilibrium at depth z0 with the rear thrusters idle: the yaw rests where the tether twist
// balances the vertical thruster's reaction torque. Throws if the depth cannot be held.
Trim trim(const VehicleParams& p, double z0);

// Equilibrium at depth z0 and yaw psi0: the rear pair's differential thrust cancels the reaction
// and twist torques (what a controller holding psi0 converges to).
Trim trim_holding_yaw(const VehicleParams& p, double z0, double psi0);

}  // namespace microrov::vehicle
