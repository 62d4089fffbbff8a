// The negative-feedback loop of a square plant P and controller K, u = K (r - y) (MATLAB's
// feedback(P*K, eye(n)) and loopsens): its closed-loop poles and the sensitivity functions seen
// at the plant input and output, as state-space models of the closed loop.
#pragma once

#include <Eigen/Dense>

#include "microrov/lti/state_space.hpp"

namespace microrov::lti {

struct FeedbackLoop {
  StateSpace input_sensitivity;   // S_i = (I + K P)^-1
  StateSpace output_sensitivity;  // S_o = (I + P K)^-1
  StateSpace complementary;       // T_o = P K (I + P K)^-1 = I - S_o
  StateSpace control;             // K S_o: from reference (or output noise) to the plant input
  Eigen::VectorXcd poles;         // closed-loop poles (of every state of P and K)
  bool stable;
};

// Throws std::invalid_argument for sizes that do not make a square loop or for mixed sample times,
// std::domain_error when I + D_P D_K is singular (the loop is not well posed).
FeedbackLoop feedback_loop(const StateSpace& plant, const StateSpace& controller);

// (I + L)^-1 of a square loop L, with the same states.
StateSpace sensitivity(const StateSpace& loop);

}  // namespace microrov::lti
