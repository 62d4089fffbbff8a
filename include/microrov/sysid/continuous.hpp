// The continuous-time form of an identified discrete model: d2c with the zero-order hold, the
// way the paper shows eq 28 from eqs 25-27 (MATLAB's d2c of an idpoly's measured channel).
#pragma once

#include "microrov/lti/transfer_function.hpp"
#include "microrov/sysid/poly_model.hpp"

namespace microrov::sysid {

struct ContinuousModel {
  lti::TransferFunction tf{lti::Poly{0.0}, lti::Poly{1.0}};
  double iodelay_s = 0.0;     // dead time after tf: the model's poles at z = 0, k of them k Ts
  bool states_added = false;  // a negative real pole was represented by a complex pair (order + 1)
};

// d2c(zoh) of G_i = B_i / (A F_i), as MATLAB's d2c of an idpoly's channel: nk > 1 samples of delay
// become a dead time of (nk - 1) Ts (the hold accounts for one sample), and G_i's poles at z = 0
// beyond them (nb = na + nf + 1: B reaches one sample further back than A F) a further Ts
// (lti::extract_delay). Negative real poles are handled as MATLAB does, by adding a state.
// Throws std::domain_error with the reason when the poles at z = 0 are not a delay
// (nb > na + nf + 1, e.g. an FIR model) or d2c has no accurate answer. c2d of tf with the delay
// gives G_i back.
ContinuousModel to_continuous(const PolyModel& m, std::size_t input = 0);

}  // namespace microrov::sysid
