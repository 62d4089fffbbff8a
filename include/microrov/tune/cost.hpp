// Integral cost functionals of a unit-step error, accumulated sample by sample (rectangle rule at
// the control period, as the loop itself runs): ITAE = sum t|e| dt, IAE = sum |e| dt,
// ISE = sum e^2 dt, ITSE = sum t e^2 dt.
//
// `engineered` is what an engineer tunes with (docs/tuning.md): the ITAE of the step the vehicle
// flies through its thrusters' limits (control::Pi's clamping anti-windup), plus the sensor noise
// the proportional gain passes to the command, the command's effort, and the Section 5 specs as a
// smooth penalty. The paper's unconstrained ITAE stays `itae`.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "microrov/control/specs.hpp"

namespace microrov::tune {

enum class Cost { itae, iae, ise, itse, engineered };

Cost parse_cost(const std::string& name);  // "itae", "iae", "ise", "itse", "engineered"
const char* to_string(Cost c);

// The integrand at time t for error e (the engineered cost's integral term is the ITAE).
inline double integrand(Cost c, double t, double e) {
  switch (c) {
    case Cost::itae: return t * std::abs(e);
    case Cost::iae: return std::abs(e);
    case Cost::ise: return e * e;
    case Cost::itse: return t * e * e;
    case Cost::engineered: return t * std::abs(e);
  }
  return 0.0;
}

// A loop that diverges is given a large finite cost that grows the earlier it diverges, so a
// search sees a slope back towards stability and never a NaN or Inf.
inline double divergence_cost(double time_of_divergence_s, double horizon_s) {
  return 1e9 * (2.0 - time_of_divergence_s / horizon_s);
}

// The settings of the engineered cost for one axis. The evaluators run a unit step in the linear
// model's deviation units; the vehicle flies a step of `step` (m or rad), so the thrusters' range
// per unit step is command_limit / step (the loop is linear up to the limit and the clamping
// anti-windup is homogeneous, so the unit step with that limit is the flown step divided by it).
struct EngineeredCost {
  double step = 0.5;                                                   // m or rad, as the vehicle flies it
  double command_limit = std::numeric_limits<double>::infinity();      // |u| in command units (thruster range)
  double noise_std = 0.0;                                              // measurement noise std (m or rad)
  control::AxisSpecs specs = control::heave_specs;
  // Weights (docs/tuning.md): noise_weight * (kp noise_std / command_limit)^2, effort_weight *
  // sum ((u - u_final)/command_limit)^2 dt, spec_weight * sum of squared relative violations.
  double noise_weight = 1e4;
  double effort_weight = 1.0;
  double spec_weight = 1e3;
};

// The terms of one evaluation: cost = itae + noise + effort + specs.
struct EngineeredTerms {
  double itae = 0.0, noise = 0.0, effort = 0.0, specs = 0.0;
  double peak_time_s = 0.0, settling_time_s = 0.0, overshoot_pct = 0.0;  // of the sampled step
  double peak_command = 0.0;                                             // max |u - u(0-)| / command_limit
  bool saturated = false;                                                // the command reached its limit
  double total() const { return itae + noise + effort + specs; }
};

// The terms from a sampled unit step (t, y: output normalised by the step; u: command deviation
// normalised by command_limit, so |u| <= 1) and its ITAE. A response that does not settle in the
// horizon counts its settling time as the horizon, a response that never passes 1 its peak time
// as the time of its largest sample: finite, and a slope towards the specs.
EngineeredTerms engineered_terms(const EngineeredCost& c, double kp, double itae, const std::vector<double>& t,
                                 const std::vector<double>& y, const std::vector<double>& u);

}  // namespace microrov::tune
