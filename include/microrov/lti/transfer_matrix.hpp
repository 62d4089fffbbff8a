// Multi-input multi-output models from SISO pieces: a transfer matrix realised in state space
// (MATLAB's ss of a tf array) and the series connection of two state-space models.
#pragma once

#include <vector>

#include "microrov/lti/state_space.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

// G[i][j] is the transfer function from input j to output i; every row the same length, every
// entry proper and of one sample time. Each non-zero entry gets its own controllable canonical
// states, so entries that share poles leave uncontrollable or unobservable copies of them; harmless
// for stable poles, but copies of a pole on the stability boundary stay in any closed loop: take
// minreal(realize(g)) then (minreal.hpp).
StateSpace realize(const std::vector<std::vector<TransferFunction>>& g);

// second(first(u)): x = [x_first; x_second]. Inner sizes and sample times must agree.
StateSpace series(const StateSpace& first, const StateSpace& second);

}  // namespace microrov::lti
