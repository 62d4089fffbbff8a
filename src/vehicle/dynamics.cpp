#include "microrov/vehicle/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace microrov::vehicle {

Commands mix(double u_heave, double u_yaw, double u_surge) { return {u_heave, u_surge + u_yaw, u_surge - u_yaw}; }

double static_thrust(const ThrusterParams& t, double command) {
  const double c = std::clamp(command, -t.max_command_units, t.max_command_units);
  if (c > t.dead_band_units) return t.gain_forward_n_per_unit * (c - t.dead_band_units);
  if (c < -t.dead_band_units) return t.gain_reverse_n_per_unit * (c + t.dead_band_units);
  return 0.0;
}

double command_for_thrust(const ThrusterParams& t, double thrust) {
  if (thrust > 0.0) return std::min(t.dead_band_units + thrust / t.gain_forward_n_per_unit, t.max_command_units);
  if (thrust < 0.0) return std::max(-t.dead_band_units + thrust / t.gain_reverse_n_per_unit, -t.max_command_units);
  return 0.0;
}

State derivative(const VehicleParams& p, const State& x, const Commands& u) {
  State d;
  const double m = p.mass_kg + p.added_mass_kg;
  const double iz = p.yaw_inertia_kg_m2 + p.added_yaw_inertia_kg_m2;
  const double paid_out = std::max(x.z, 0.0);  // tether in the water grows with depth

  d.z = x.w;
  const double heave_drag = p.heave_linear_drag_n_s_per_m * x.w +
                            (p.heave_quadratic_drag_n_s2_per_m2 + p.tether_quadratic_drag_n_s2_per_m3 * paid_out) * x.w * std::abs(x.w);
  d.w = (x.thrust_vertical - heave_drag - p.tether_depth_stiffness_n_per_m * x.tether - p.net_buoyancy_n) / m;
  d.tether = p.tether_depth_lag_s > 0.0 ? (x.z - x.tether) / p.tether_depth_lag_s : x.w;

  d.thrust_vertical = (static_thrust(p.vertical, u.vertical) - x.thrust_vertical) / p.vertical.time_constant_s;
  d.thrust_left = (static_thrust(p.rear, u.left) - x.thrust_left) / p.rear.time_constant_s;
  d.thrust_right = (static_thrust(p.rear, u.right) - x.thrust_right) / p.rear.time_constant_s;

  // Surge: the rear pair's common-mode thrust against the frame's drag and the tether's, which
  // grows with the tether paid out (depth plus horizontal range from the launch point). At rest
  // with no common-mode thrust (depth and heading holds) every term below is zero: skipping the
  // range and the track's cos/sin, most of this function's cost, changes no result.
  if (x.u != 0.0 || x.thrust_left + x.thrust_right != 0.0) {
    const double range = std::hypot(x.north, x.east);
    const double surge_drag = p.surge_linear_drag_n_s_per_m * x.u +
                              (p.surge_quadratic_drag_n_s2_per_m2 + p.tether_surge_drag_n_s2_per_m3 * (paid_out + range)) * x.u * std::abs(x.u);
    d.u = (x.thrust_left + x.thrust_right - surge_drag) / (p.mass_kg + p.surge_added_mass_kg);
    d.north = x.u * std::cos(x.psi);
    d.east = x.u * std::sin(x.psi);
  }

  d.psi = x.r;
  const double yaw_torque = p.thruster_arm_m * (x.thrust_left - x.thrust_right);
  const double yaw_drag = p.yaw_linear_drag_n_m_s_per_rad * x.r + p.yaw_quadratic_drag_n_m_s2_per_rad2 * x.r * std::abs(x.r);
  // Coupling: the single vertical thruster's reaction torque (nothing counters it: propeller
  // drag torque with the thrust, rotor acceleration while the thrust changes) and the drag
  // torque the open frame feels when moving in heave (eqs 12-13).
  const double coupling = p.thruster_reaction_m * x.thrust_vertical + p.thruster_spin_up_reaction_m_s * d.thrust_vertical +
                          p.heave_yaw_coupling_n_m_s_per_m * x.w;
  d.r = (yaw_torque - yaw_drag - p.tether_twist_stiffness_n_m_per_rad * x.psi + coupling) / iz;
  return d;
}

void apply_surface(State& x) {
  if (x.z < 0.0) {
    x.z = 0.0;
    x.w = std::max(x.w, 0.0);
  }
}

Trim trim(const VehicleParams& p, double z0) {
  if (!(z0 >= 0.0) || !std::isfinite(z0)) throw std::invalid_argument("trim: depth must be >= 0");
  Trim t;
  State& x = t.state;
  x.z = z0;
  x.tether = z0;
  x.thrust_vertical = p.tether_depth_stiffness_n_per_m * z0 + p.net_buoyancy_n;
  const double reach = p.vertical.max_command_units - p.vertical.dead_band_units;
  const double max_thrust = (x.thrust_vertical >= 0.0 ? p.vertical.gain_forward_n_per_unit : p.vertical.gain_reverse_n_per_unit) * reach;
  if (std::abs(x.thrust_vertical) >= max_thrust) throw std::invalid_argument("trim: the vertical thruster cannot hold this depth");
  t.u_heave = command_for_thrust(p.vertical, x.thrust_vertical);
  x.psi = p.tether_twist_stiffness_n_m_per_rad > 0.0
              ? p.thruster_reaction_m * x.thrust_vertical / p.tether_twist_stiffness_n_m_per_rad
              : 0.0;
  return t;
}

Trim trim_holding_yaw(const VehicleParams& p, double z0, double psi0) {
  Trim t = trim(p, z0);
  State& x = t.state;
  x.psi = psi0;
  // Torque the rear pair must supply, then the differential command giving it (monotonic in
  // u_yaw, so bisection over the command range).
  const double needed = p.tether_twist_stiffness_n_m_per_rad * psi0 - p.thruster_reaction_m * x.thrust_vertical;
  auto torque = [&](double u) {
    const Commands c = mix(t.u_heave, u);
    return p.thruster_arm_m * (static_thrust(p.rear, c.left) - static_thrust(p.rear, c.right));
  };
  double lo = -p.rear.max_command_units, hi = p.rear.max_command_units;
  if (needed < torque(lo) || needed > torque(hi)) throw std::invalid_argument("trim: the rear thrusters cannot hold this yaw");
  for (int i = 0; i < 200 && hi - lo > 1e-12 * p.rear.max_command_units; ++i) {
    const double mid = 0.5 * (lo + hi);
    (torque(mid) < needed ? lo : hi) = mid;
  }
  t.u_yaw = 0.5 * (lo + hi);
  const Commands c = mix(t.u_heave, t.u_yaw);
  x.thrust_left = static_thrust(p.rear, c.left);
  x.thrust_right = static_thrust(p.rear, c.right);
  return t;
}

}  // namespace microrov::vehicle
