// Minimal realisation of a transfer function: cancel pole/zero pairs that coincide.
#pragma once

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

// Removes every zero that lies within tol (relative to max(1, |pole|)) of a pole, pairing each
// pole with at most one zero. The high-frequency gain is kept. MATLAB's default tol is sqrt(eps).
TransferFunction minreal(const TransferFunction& sys, double tol = 1.4901161193847656e-08);

}  // namespace microrov::lti
