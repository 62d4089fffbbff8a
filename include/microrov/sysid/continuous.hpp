// The continuous-time form of an identified discrete model: d2c with the zero-order hold, the
// way the paper shows eq 28 from eqs 25-27 (MATLAB's d2c of an idpoly's measured channel).
#pragma once

#include "microrov/lti/transfer_function.hpp"
#include "microrov/sysid/poly_model.hpp"

namespace microrov::sysid {

struct ContinuousModel {
  lti::TransferFunction tf{lti::Poly{0.0}, lti::Poly{1.0}};
  double iodelay_s = 0.0;     // delay beyond the one sample the zero-order hold itself implies
  bool states_added = false;  // a negative real pole was represented by a complex pair (order + 1)
};

// d2c(zoh) of G_i = B_i / (A F_i). A delay of nk > 1 samples becomes an input-output delay of
// (nk - 1) Ts, as MATLAB converts it. Negative real poles are handled as MATLAB does, by adding
// a state. Throws std::domain_error (from lti::d2c) for a pole at z = 0, which has no continuous
// equivalent.
ContinuousModel to_continuous(const PolyModel& m, std::size_t input = 0);

}  // namespace microrov::sysid
