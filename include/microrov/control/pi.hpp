// Discrete PI(D) controller for a fixed sample time, shared by the firmware and the host.
// Freestanding C++14: no STL, no heap, no exceptions; float or double by template.
//
//   u = kp e + I + D + F,  e = setpoint - measurement,  I[k+1] = I[k] + ts ki e[k]
//   D: derivative of the measurement (no kick on setpoint steps) through a first-order filter.
//   F: an optional feed-forward given with each sample.
//
// The integrator stores the integral term itself (not the integral of e), so changing ki never
// makes the output jump; changing kp is made bumpless by moving the integrator. Manual mode
// forces the output and keeps the integrator tracking it, so the return to automatic is bumpless
// and the integrator is never thrown away by a mode change.
#ifndef MICROROV_CONTROL_PI_HPP
#define MICROROV_CONTROL_PI_HPP

#include "microrov/control/float_ops.hpp"

namespace microrov {
namespace control {

enum class AntiWindup : unsigned char {
  none,
  clamping,          // stop integrating while the output is saturated in the error's direction
  back_calculation,  // bleed the integrator by kt (u_limited - u_unlimited)
};

template <typename T>
struct PiConfig {
  T kp = T(0);
  T ki = T(0);
  T kd = T(0);
  T derivative_tau = T(0);  // s, first-order filter on the derivative (0 = unfiltered)
  T ts = T(0.02);           // s, sample time (> 0)
  T out_min = T(-1e30);
  T out_max = T(1e30);
  AntiWindup anti_windup = AntiWindup::clamping;
  T tracking_gain = T(0);   // kt in 1/s for back-calculation (0: use ki / kp, or 1/ts if kp = 0)
};

// The terms a build of Pi carries. PiLean fits the ATmega328P: no derivative (kd is taken as 0),
// no back-calculation (clamping stands in) and symmetric limits (out_min is taken as -out_max,
// as the thrusters' are), which is about 500 bytes of its flash and 250 cycles of its control
// step less. The host keeps PiFull.
struct PiFull {
  static constexpr bool derivative = true;
  static constexpr bool back_calculation = true;
  static constexpr bool symmetric_limits = false;  // found at run time
};
struct PiLean {
  static constexpr bool derivative = false;
  static constexpr bool back_calculation = false;
  static constexpr bool symmetric_limits = true;
};

template <typename T, typename Terms = PiFull>
class Pi {
 public:
  explicit Pi(const PiConfig<T>& config) : c_(config) { derive(); }

  // One sample: returns the limited output. feedforward is added inside the limits (a known
  // disturbance cancelled before the error shows it); in manual the integrator tracks with it,
  // so that automatic takes over without a bump. Each comparison is made once and reused: on
  // the ATmega328P a float compare is a library call, and this is the firmware's control step.
  T update(T setpoint, T measurement, T feedforward = T(0)) {
    T d = T(0);
    if (Terms::derivative && has_d_) {
      if (has_last_) d_ = (c_.derivative_tau * d_ - c_.kd * (measurement - last_y_)) / (c_.derivative_tau + c_.ts);
      d = d_;
    }
    last_y_ = measurement;
    has_last_ = true;
    return from_error(setpoint - measurement, d, feedforward);
  }

  // The same with the error formed by the caller (the firmware's wrapped heading error), for
  // builds without the derivative, which acts on the measurement.
  T update_error(T e, T feedforward = T(0)) {
    static_assert(!Terms::derivative, "the derivative acts on the measurement: use update()");
    return from_error(e, T(0), feedforward);
  }

  // New gains without a bump: the output at the last error stays what it was.
  void set_gains(T kp, T ki, T kd = T(0)) {
    integrator_ -= (kp - c_.kp) * last_e_;
    c_.kp = kp;
    c_.ki = ki;
    c_.kd = kd;
    derive();
  }

  void set_limits(T out_min, T out_max) {
    c_.out_min = out_min;
    c_.out_max = out_max;
    derive();
  }

  // Manual mode: the output is u until set_automatic(); the integrator tracks it.
  void set_manual(T u) {
    manual_ = true;
    manual_out_ = u;
  }
  void set_automatic() { manual_ = false; }
  bool is_manual() const { return manual_; }

  // Clears the history; the integrator starts from the given value (default 0).
  void reset(T integrator = T(0)) {
    integrator_ = integrator;
    d_ = T(0);
    last_e_ = T(0);
    has_last_ = false;
    out_ = T(0);
    saturated_ = false;
  }

  T integrator() const { return integrator_; }
  T output() const { return out_; }
  bool saturated() const { return saturated_; }
  const PiConfig<T>& config() const { return c_; }

 private:
  T from_error(T e, T d, T feedforward) {
    last_e_ = e;
    if (manual_) {
      // Track: the integrator takes whatever makes the automatic output equal the manual one.
      out_ = clamp(manual_out_);
      integrator_ = out_ - c_.kp * e - d - feedforward;
      saturated_ = out_ != manual_out_;
      return out_;
    }
    T unlimited = c_.kp * e + integrator_;
    if (Terms::derivative && has_d_) unlimited += d;
    if (!is_zero(feedforward)) unlimited += feedforward;
    // Symmetric limits (the thrusters') take one comparison of |u| and the sign bit.
    bool high, low;
    if (Terms::symmetric_limits || symmetric_) {
      const bool out = greater_than_nonnegative(magnitude(unlimited), c_.out_max);  // out_max >= 0 here
      high = out && !__builtin_signbit(unlimited);
      low = out && !high;
    } else {
      high = unlimited > c_.out_max;
      low = !high && unlimited < c_.out_min;
    }
    out_ = high ? c_.out_max : (low ? c_.out_min : unlimited);
    saturated_ = high || low;
    switch (c_.anti_windup) {
      case AntiWindup::none:
        integrator_ += ts_ki_ * e;
        break;
      case AntiWindup::clamping: {
        const bool pushing_out = (high && is_positive(e)) || (low && is_negative(e));
        if (!pushing_out) integrator_ += ts_ki_ * e;
        break;
      }
      case AntiWindup::back_calculation:
        if (Terms::back_calculation) integrator_ += c_.ts * (c_.ki * e + tracking_gain() * (out_ - unlimited));
        break;
    }
    return out_;
  }

  T clamp(T u) const {
    if (Terms::symmetric_limits) return magnitude(u) > c_.out_max ? with_sign_of(c_.out_max, u) : u;
    return u > c_.out_max ? c_.out_max : (u < c_.out_min ? c_.out_min : u);
  }
  T tracking_gain() const {
    if (c_.tracking_gain > T(0)) return c_.tracking_gain;
    if (c_.kp != T(0) && c_.ki != T(0)) return c_.ki / c_.kp;  // kt = 1/Ti, the usual choice
    return T(1) / c_.ts;
  }

  // ts ki is what the integrator uses ((ts ki) e, the order the sum was always taken in), and
  // has_d_ skips the derivative's arithmetic when kd = 0.
  void derive() {
    if (!Terms::derivative) c_.kd = T(0);
    if (!Terms::back_calculation && c_.anti_windup == AntiWindup::back_calculation) c_.anti_windup = AntiWindup::clamping;
    ts_ki_ = c_.ts * c_.ki;
    has_d_ = c_.kd != T(0);
    if (Terms::symmetric_limits) c_.out_min = -c_.out_max;
    symmetric_ = Terms::symmetric_limits || c_.out_min == -c_.out_max;
  }

  PiConfig<T> c_;
  T ts_ki_ = T(0);
  T integrator_ = T(0);
  T d_ = T(0);
  T last_y_ = T(0);
  T last_e_ = T(0);
  T out_ = T(0);
  T manual_out_ = T(0);
  bool has_d_ = false;
  bool symmetric_ = false;
  bool has_last_ = false;
  bool manual_ = false;
  bool saturated_ = false;
};

}  // namespace control
}  // namespace microrov

#endif
