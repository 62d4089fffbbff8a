// Integral cost functionals of a unit-step error, accumulated sample by sample (rectangle rule at
// the control period, as the loop itself runs): ITAE = sum t|e| dt, IAE = sum |e| dt,
// ISE = sum e^2 dt, ITSE = sum t e^2 dt.
#pragma once

#include <cmath>
#include <string>

namespace microrov::tune {

enum class Cost { itae, iae, ise, itse };

Cost parse_cost(const std::string& name);  // "itae", "iae", "ise", "itse"
const char* to_string(Cost c);

// The integrand at time t for error e.
inline double integrand(Cost c, double t, double e) {
  switch (c) {
    case Cost::itae: return t * std::abs(e);
    case Cost::iae: return std::abs(e);
    case Cost::ise: return e * e;
    case Cost::itse: return t * e * e;
  }
  return 0.0;
}

// A loop that diverges is given a large finite cost that grows the earlier it diverges, so a
// search sees a slope back towards stability and never a NaN or Inf.
inline double divergence_cost(double time_of_divergence_s, double horizon_s) {
  return 1e9 * (2.0 - time_of_divergence_s / horizon_s);
}

}  // namespace microrov::tune
