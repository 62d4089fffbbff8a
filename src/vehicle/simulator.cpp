#include "microrov/vehicle/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace microrov::vehicle {

namespace {
State axpy(const State& x, double h, const State& d) {
  return {x.z + h * d.z,
          x.w + h * d.w,
          x.psi + h * d.psi,
          x.r + h * d.r,
          x.tether + h * d.tether,
          x.thrust_vertical + h * d.thrust_vertical,
          x.thrust_left + h * d.thrust_left,
          x.thrust_right + h * d.thrust_right,
          x.u + h * d.u,
          x.north + h * d.north,
          x.east + h * d.east};
}
}  // namespace

Simulator::Simulator(const VehicleParams& p, std::uint64_t seed, const State& initial)
    : p_(p), x_(initial), seed_(seed), depth_(p.depth_sensor, seed), gyro_(p.gyro, seed, initial.psi) {}

Commands Simulator::settle(double depth_m, std::optional<double> yaw_rad) {
  const Trim t = yaw_rad ? trim_holding_yaw(p_, depth_m, *yaw_rad) : trim(p_, depth_m);
  x_ = t.state;
  u_ = mix(t.u_heave, t.u_yaw);
  steps_ = 0;
  depth_ = DepthSensor(p_.depth_sensor, seed_);
  gyro_ = Gyro(p_.gyro, seed_, x_.psi);
  return u_;
}

void Simulator::step(double h) {
  const State k1 = derivative(p_, x_, u_);
  const State k2 = derivative(p_, axpy(x_, h / 2, k1), u_);
  const State k3 = derivative(p_, axpy(x_, h / 2, k2), u_);
  const State k4 = derivative(p_, axpy(x_, h, k3), u_);
  State next = x_;
  next.z += h / 6 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z);
  next.w += h / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w);
  next.psi += h / 6 * (k1.psi + 2 * k2.psi + 2 * k3.psi + k4.psi);
  next.r += h / 6 * (k1.r + 2 * k2.r + 2 * k3.r + k4.r);
  next.tether += h / 6 * (k1.tether + 2 * k2.tether + 2 * k3.tether + k4.tether);
  next.thrust_vertical += h / 6 * (k1.thrust_vertical + 2 * k2.thrust_vertical + 2 * k3.thrust_vertical + k4.thrust_vertical);
  next.thrust_left += h / 6 * (k1.thrust_left + 2 * k2.thrust_left + 2 * k3.thrust_left + k4.thrust_left);
  next.thrust_right += h / 6 * (k1.thrust_right + 2 * k2.thrust_right + 2 * k3.thrust_right + k4.thrust_right);
  next.u += h / 6 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u);
  next.north += h / 6 * (k1.north + 2 * k2.north + 2 * k3.north + k4.north);
  next.east += h / 6 * (k1.east + 2 * k2.east + 2 * k3.east + k4.east);
  apply_surface(next);
  x_ = next;
}

void Simulator::advance(double duration_s) {
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) throw std::invalid_argument("advance: duration must be >= 0");
  const double n = duration_s / p_.internal_step_s;
  const auto steps = static_cast<long long>(std::llround(n));
  if (std::abs(n - static_cast<double>(steps)) > 1e-6 * std::max(1.0, n))
    throw std::invalid_argument("advance: duration must be a whole number of internal steps");
  for (long long i = 0; i < steps; ++i) {
    step(p_.internal_step_s);
    ++steps_;
    // Sensors sample on the internal time grid, each at its own rate.
    const double t = time();
    depth_.sample(t, x_.z);
    gyro_.sample(t, x_.r, x_.psi);
  }
}

Measurement Simulator::measure() {
  const double t = time();
  if (steps_ == 0) {
    depth_.sample(t, x_.z);
    gyro_.sample(t, x_.r, x_.psi);
  }
  return {depth_.sample(t, x_.z), gyro_.heading(), gyro_.rate()};
}

Truth Simulator::truth() const {
  return {x_.z, x_.w, x_.psi, x_.r, x_.thrust_vertical, x_.thrust_left, x_.thrust_right, x_.u, x_.north, x_.east};
}

double fastest_time_constant(const VehicleParams& p) {
  double tau = std::min(p.vertical.time_constant_s, p.rear.time_constant_s);
  if (p.tether_depth_lag_s > 0.0) tau = std::min(tau, p.tether_depth_lag_s);
  auto drag = [&tau](double inertia, double linear_drag) {
    if (linear_drag > 0.0) tau = std::min(tau, inertia / linear_drag);
  };
  drag(p.mass_kg + p.added_mass_kg, p.heave_linear_drag_n_s_per_m);
  drag(p.yaw_inertia_kg_m2 + p.added_yaw_inertia_kg_m2, p.yaw_linear_drag_n_m_s_per_rad);
  drag(p.mass_kg + p.surge_added_mass_kg, p.surge_linear_drag_n_s_per_m);
  return tau;
}

double max_internal_step(const VehicleParams& p) { return 0.5 * fastest_time_constant(p); }

double fast_step(const VehicleParams& p) {
  const double period = 1.0 / p.control_rate_hz;
  const double bound = std::min({max_internal_step(p), 1.0 / p.depth_sensor.rate_hz, 1.0 / p.gyro.rate_hz});
  if (!(bound > 0.0)) throw std::invalid_argument("fast_step: the model has a zero time constant");
  // The fewest whole steps per control period that respect the bound (a part in 1e9 of slack so
  // that a period exactly twice the bound takes two steps, not three).
  const double n = std::max(1.0, std::ceil(period / bound * (1.0 - 1e-9)));
  return period / n;
}

}  // namespace microrov::vehicle
