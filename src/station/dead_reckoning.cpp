#include "microrov/station/dead_reckoning.hpp"

#include <algorithm>
#include <cmath>

#include "microrov/vehicle/dynamics.hpp"

namespace microrov::station {

void DeadReckoning::reset() {
  t_ = -1.0;
  u_ = north_ = east_ = thrust_ = 0.0;
}

void DeadReckoning::update(double t_s, double left_units, double right_units, double heading_rad, double depth_m) {
  if (!std::isfinite(t_s) || !std::isfinite(left_units) || !std::isfinite(right_units) || !std::isfinite(heading_rad) ||
      !std::isfinite(depth_m))
    return;
  if (t_ >= 0.0 && t_s < t_) reset();
  if (t_ < 0.0 || t_s - t_ > max_gap_s) {
    t_ = t_s;
    return;
  }
  const double target = vehicle::static_thrust(p_.rear, left_units) + vehicle::static_thrust(p_.rear, right_units);
  const double mass = p_.mass_kg + p_.surge_added_mass_kg;
  // The surge time constant is seconds; 10 ms sub-steps keep the explicit update exact enough
  // for telemetry that may arrive late or in bursts.
  constexpr double h_max = 0.01;
  const double before[] = {u_, north_, east_, thrust_};
  double left = t_s - t_;
  while (left > 1e-12) {
    const double h = std::min(h_max, left);
    const double tau = p_.rear.time_constant_s;
    thrust_ += tau > 0.0 ? (target - thrust_) * (1.0 - std::exp(-h / tau)) : target - thrust_;
    const double paid_out = std::max(depth_m, 0.0) + std::hypot(north_, east_);
    const double drag = p_.surge_linear_drag_n_s_per_m * u_ +
                        (p_.surge_quadratic_drag_n_s2_per_m2 + p_.tether_surge_drag_n_s2_per_m3 * paid_out) * u_ * std::abs(u_);
    u_ += h * (thrust_ - drag) / mass;
    north_ += h * u_ * std::cos(heading_rad);
    east_ += h * u_ * std::sin(heading_rad);
    left -= h;
  }
  if (!std::isfinite(u_) || !std::isfinite(north_) || !std::isfinite(east_) || !std::isfinite(thrust_)) {
    // Commands or a depth far outside the model (a corrupted frame) overflowed it: hold.
    u_ = before[0];
    north_ = before[1];
    east_ = before[2];
    thrust_ = before[3];
  }
  t_ = t_s;
}

}  // namespace microrov::station
