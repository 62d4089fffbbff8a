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

// A continuous model followed by a dead time, G(s) e^{-s delay_s}: what d2c makes of the poles of
// a discrete model at z = 0, z^-k being a delay of k Ts (MATLAB's d2c puts it into ioDelay).
struct DelayedTransferFunction {
  TransferFunction tf;
  double delay_s = 0.0;
};

StateSpace c2d(const StateSpace& sys, double ts, const C2dOptions& opt = {});
TransferFunction c2d(const TransferFunction& sys, double ts, const C2dOptions& opt = {});
// c2d(G) z^-k for G(s) e^{-s k ts}; a delay that is not a whole number of samples is refused
// (std::invalid_argument).
TransferFunction c2d(const DelayedTransferFunction& sys, double ts, const C2dOptions& opt = {});

// Refuses (std::domain_error, naming the pole) eigenvalues at z = 0, a cluster of them split by
// round-off included, and, with zoh and foh, a result that does not sample back to the model.
StateSpace d2c(const StateSpace& sys, const D2cOptions& opt = {});

// G(z) = z^-k H(z) with H (discrete) free of poles at the origin, and the delay k Ts. The poles at
// z = 0 are the denominator's trailing coefficients that vanish to round-off (exact z factors),
// counted before any root is computed, less the zeros at z = 0 that cancel them. Refuses
// (std::domain_error, with the reason) poles at the origin that are not all a delay: z^-k H with
// H improper, a moving average (e.g. z^-1 + 0.5 z^-2) that no single dead time represents.
DelayedTransferFunction extract_delay(const TransferFunction& sys);

// d2c of G(z) = z^-k H(z) (extract_delay): d2c(H) followed by a delay of k Ts. Refuses with
// std::domain_error and the reason what extract_delay and d2c(StateSpace) refuse, and a result
// that does not sample back to H: c2d(result) must match H's coefficients to d2c_tolerance.
DelayedTransferFunction d2c_with_delay(const TransferFunction& sys, const D2cOptions& opt = {});
// d2c_with_delay for a model without poles at z = 0; a delay is refused (std::domain_error naming
// it), since a transfer function cannot hold it.
TransferFunction d2c(const TransferFunction& sys, const D2cOptions& opt = {});

// The largest relative coefficient error d2c accepts when it samples its result back. Sound
// results miss by 1e-16 to 1e-7 (poles crowded near z = 1 make the coefficients' own round-off
// count); the wrong ones this check stops missed by 1e-3 and more.
inline constexpr double d2c_tolerance = 1e-6;

// Matrix exponential of A*t and the integral of exp(A*tau) over [0, t]: the zero-order-hold
// transition and input matrices when the latter is multiplied by B. Shared by c2d and simulation.
void expm_integral(const Eigen::MatrixXd& a, double t, Eigen::MatrixXd& phi, Eigen::MatrixXd& gamma);

}  // namespace microrov::lti
