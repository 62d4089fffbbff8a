// Minimal realisations: a transfer function without coinciding pole/zero pairs, a state-space
// model without uncontrollable or unobservable modes (MATLAB's minreal).
#pragma once

#include "microrov/lti/state_space.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

// Removes every zero that lies within tol (relative to max(1, |pole|)) of a pole, pairing each
// pole with at most one zero. The high-frequency gain is kept. MATLAB's default tol is sqrt(eps).
TransferFunction minreal(const TransferFunction& sys, double tol = 1.4901161193847656e-08);

// The part of (A, B, C) that is both controllable and observable, by orthogonal projections on the
// reachable subspaces of (A, B) and of the dual (A', C') (ranks decided at 1e-9 relative): the same
// transfer matrix with no hidden modes. Hidden copies of poles on the stability boundary (a
// transfer matrix's entries realised one by one share them) would make a stable loop look unstable.
StateSpace minreal(const StateSpace& sys);

}  // namespace microrov::lti
