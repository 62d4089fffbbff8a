// Step-response characteristics with MATLAB's stepinfo conventions (R2021a and later), for a
// model from yinit = 0 (the value before the step) over all t >= 0 (docs/lti.md):
// - rise time: from 10 % to 90 % of the change y_final - yinit (limits configurable);
// - settling time: the last time the error |y - y_final| exceeds the threshold (2 %) times the
//   peak of that error, i.e. from then on it stays inside the band;
// - overshoot and undershoot in % of |y_final - yinit|; peak = sup |y| and where it is reached,
//   peak_time = +inf when the response never exceeds |y_final| (approached, never reached);
// - settling min / max: inf and sup of y once the response has reached the upper rise limit
//   (y_final, the limit, included).
#pragma once

#include <vector>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

struct StepInfoOptions {
  double settling_threshold = 0.02;
  double rise_low = 0.1;
  double rise_high = 0.9;
};

struct StepInfo {
  enum class Status {
    ok,
    unstable,     // a pole in the right half-plane (outside the unit circle): no final value
    not_settled,  // marginally stable (poles on the stability boundary): never settles
    no_change,    // the final value equals the initial one: rise and overshoot are undefined
  };
  Status status = Status::ok;
  // Only meaningful when status == ok.
  double rise_time = 0.0;
  double settling_time = 0.0;
  double settling_min = 0.0;
  double settling_max = 0.0;
  double overshoot = 0.0;   // percent
  double undershoot = 0.0;  // percent
  double peak = 0.0;
  double peak_time = 0.0;
  double steady_state = 0.0;

  bool ok() const { return status == Status::ok; }
};

const char* to_string(StepInfo::Status s);

// Characteristics of the model's unit step response, y_final = dcgain. Continuous models: exact,
// from the closed form of the response (residues, t^k e^{pt} terms for repeated poles), every
// event bracketed on a grid that resolves each mode and zero and solved to machine precision, up
// to a horizon after which an envelope bound proves that nothing changes. Discrete models: at
// their samples, up to a sample after which a Lyapunov bound proves the same. Biproper models
// start from their feed-through y(0+) = D; improper ones throw std::invalid_argument.
StepInfo step_info(const TransferFunction& sys, const StepInfoOptions& opt = {});

// Characteristics of sampled data, with yinit = y.front() and the given final value (MATLAB's
// stepinfo(y, t, yfinal, yinit)); times are interpolated linearly between samples.
StepInfo step_info(const std::vector<double>& t, const std::vector<double>& y, double y_final,
                   const StepInfoOptions& opt = {});

}  // namespace microrov::lti
