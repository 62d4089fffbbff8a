// Conversions between continuous and discrete models: c2d and d2c with the zero-order hold,
// first-order (triangle) hold and Tustin methods, as MATLAB's c2d/d2c.
#pragma once

#include "microrov/lti/state_space.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

enum class Method { zoh, foh, tustin };

// "zoh", "foh", "tustin" (also "bilinear"); throws std::invalid_argument for anything else.
Method parse_method(const std::string& name);
const char* to_string(Method m);

struct C2dOptions {
  Method method = Method::zoh;
  double prewarp_rad_s = 0.0;  // Tustin only: frequency matched exactly (0 = no pre-warping)
};

struct D2cOptions {
  Method method = Method::zoh;
  double prewarp_rad_s = 0.0;
  // zoh only: a real pole on the negative real axis has no real continuous equivalent of the same
  // order. With add_states, each is given an extra (uncontrollable) state so that a complex pair
  // at log(|z|)/Ts +/- j*pi/Ts represents it, as MATLAB does. Without it, d2c refuses.
  bool add_states = false;
};

StateSpace c2d(const StateSpace& sys, double ts, const C2dOptions& opt = {});
TransferFunction c2d(const TransferFunction& sys, double ts, const C2dOptions& opt = {});

StateSpace d2c(const StateSpace& sys, const D2cOptions& opt = {});
TransferFunction d2c(const TransferFunction& sys, const D2cOptions& opt = {});

// Matrix exponential of A*t and the integral of exp(A*tau) over [0, t]: the zero-order-hold
// transition and input matrices when the latter is multiplied by B. Shared by c2d and simulation.
void expm_integral(const Eigen::MatrixXd& a, double t, Eigen::MatrixXd& phi, Eigen::MatrixXd& gamma);

}  // namespace microrov::lti
