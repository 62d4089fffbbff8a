// Continuous PID controller as a transfer function, in MATLAB's parallel form.
#pragma once

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

// kp + ki/s + kd s / (tf s + 1); tf = 0 gives an ideal derivative (improper when kd != 0).
TransferFunction pid(double kp, double ki, double kd = 0.0, double tf = 0.0);

}  // namespace microrov::lti
