#include "microrov/lti/pid.hpp"

#include <cmath>
#include <stdexcept>

namespace microrov::lti {

TransferFunction pid(double kp, double ki, double kd, double tf) {
  if (!std::isfinite(kp) || !std::isfinite(ki) || !std::isfinite(kd) || !std::isfinite(tf) || tf < 0.0)
    throw std::invalid_argument("pid: gains must be finite and the filter time constant non-negative");
  // Over the common denominator s (tf s + 1):
  // kp s (tf s + 1) + ki (tf s + 1) + kd s^2
  const Poly num{kp * tf + kd, kp + ki * tf, ki};
  if (ki == 0.0 && kd == 0.0) return TransferFunction::gain(kp);
  if (ki == 0.0) return make_tf_trimmed({kp * tf + kd, kp}, {tf, 1.0}, 0.0);
  return make_tf_trimmed(num, {tf, 1.0, 0.0}, 0.0);
}

}  // namespace microrov::lti
