// Root locus: closed-loop poles of 1 + k G(s) = 0 against the gain k.
#pragma once

#include <vector>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

struct RootLocus {
  std::vector<double> gains;
  // branches[i][j]: closed-loop pole j at gains[i]. Each column follows one branch: poles are
  // matched to the nearest ones of the previous gain, so the columns trace continuous curves.
  std::vector<Roots> branches;
};

// Closed-loop poles for the given gains (k >= 0, negative feedback). With no gains, a grid from 0
// to a gain where every branch has come close to its asymptote or zero, refined log-spaced.
RootLocus rlocus(const TransferFunction& sys, std::vector<double> gains = {});

// Closed-loop poles of 1 + k G = 0 at one gain.
Roots closed_loop_poles(const TransferFunction& sys, double k);

}  // namespace microrov::lti
