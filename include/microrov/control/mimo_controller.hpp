// The vehicle's two loops together (heave and yaw PI), the thruster mixing and per-thruster
// limits, and an optional heave->yaw feed-forward for the known coupling (the vertical
// thruster's reaction torque). Freestanding C++14: host and firmware run this same code.
#ifndef MICROROV_CONTROL_MIMO_CONTROLLER_HPP
#define MICROROV_CONTROL_MIMO_CONTROLLER_HPP

#include "microrov/control/float_ops.hpp"
#include "microrov/control/pi.hpp"

namespace microrov {
namespace control {

template <typename T>
struct ThrusterCommands {
  T vertical = T(0);
  T left = T(0);
  T right = T(0);
};

template <typename T>
struct MimoConfig {
  PiConfig<T> heave;  // output: u_heave, the vertical thruster command
  PiConfig<T> yaw;    // output: u_yaw, the differential command F_diff
  T vertical_limit = T(500);  // |command| per thruster, in command units
  T rear_limit = T(300);
  // u_yaw += heave_to_yaw_ff * u_heave: cancels the reaction torque of the vertical thruster
  // before the yaw error shows it (0 = off, the paper's controller).
  T heave_to_yaw_ff = T(0);
};

// Terms: the Pi build of both loops (PiFull, or PiLean on the firmware).
template <typename T, typename Terms = PiFull>
class MimoController {
 public:
  explicit MimoController(const MimoConfig<T>& c) : c_(c), heave_(c.heave), yaw_(c.yaw) {}

  // One control period. surge is an open-loop forward command shared by the rear pair.
  ThrusterCommands<T> update(T depth_sp, T depth, T yaw_sp, T yaw, T surge = T(0)) {
    u_heave_ = heave_.update(depth_sp, depth);
    u_yaw_ = yaw_.update(yaw_sp, yaw, feedforward());
    return mix(surge);
  }

  // The same with the heading error formed by the caller (wrapped to [-pi, pi): the firmware),
  // for builds without the derivative (PiLean).
  ThrusterCommands<T> update_with_yaw_error(T depth_sp, T depth, T yaw_error, T surge = T(0)) {
    u_heave_ = heave_.update(depth_sp, depth);
    u_yaw_ = yaw_.update_error(yaw_error, feedforward());
    return mix(surge);
  }

  Pi<T, Terms>& heave() { return heave_; }
  Pi<T, Terms>& yaw() { return yaw_; }
  T u_heave() const { return u_heave_; }
  T u_yaw() const { return u_yaw_; }
  void set_heave_to_yaw_ff(T k) { c_.heave_to_yaw_ff = k; }

 private:
  // The feed-forward goes into the yaw PI (inside its limits and anti-windup, and tracked in
  // manual, so engaging the yaw hold with it on is bumpless). Skipped when off: a float
  // multiply is ~150 cycles of the firmware's control step.
  T feedforward() const { return is_zero(c_.heave_to_yaw_ff) ? T(0) : c_.heave_to_yaw_ff * u_heave_; }

  ThrusterCommands<T> mix(T surge) const {
    ThrusterCommands<T> out;
    out.vertical = clamp(u_heave_, c_.vertical_limit);
    // The differential part keeps priority over surge when a rear thruster saturates: the
    // heading matters more than speed.
    const T yaw_part = clamp(u_yaw_, c_.rear_limit);
    if (is_zero(surge)) {  // no surge: ~300 cycles less on the ATmega328P
      out.left = yaw_part;
      out.right = -yaw_part;
      return out;
    }
    const T room = c_.rear_limit - magnitude(yaw_part);  // >= 0: yaw_part is within the limit
    const T surge_part = clamp(surge, room);
    out.left = surge_part + yaw_part;
    out.right = surge_part - yaw_part;
    return out;
  }

  // limit >= 0 (the thrusters' limits, the room left by yaw): one integer comparison on the
  // ATmega328P instead of a float one.
  static T clamp(T v, T limit) { return greater_than_nonnegative(magnitude(v), limit) ? with_sign_of(limit, v) : v; }

  MimoConfig<T> c_;
  Pi<T, Terms> heave_;
  Pi<T, Terms> yaw_;
  T u_heave_ = T(0);
  T u_yaw_ = T(0);
};

}  // namespace control
}  // namespace microrov

#endif
