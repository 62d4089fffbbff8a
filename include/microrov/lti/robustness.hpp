// Robustness of a square MIMO loop (plant P, controller K, u = K (r - y)), as MATLAB's diskmargin(P, K):
//  - loop-at-a-time disk margins at the plant input and output: one channel perturbed, the others
//    closed (the SISO disk margin of the diagonal entry of S_i or S_o);
//  - multiloop disk margins: every channel perturbed at once by independent factors,
//    alpha = 1 / max_w mu(S(jw) + (sigma - 1) / 2 I) with mu's D-scaling upper bound (mu.hpp), so
//    alpha is a lower bound on the true multiloop margin (equal to it for up to three channels);
//  - the peaks of sigma_max of S_o, T_o and K S_o over frequency (computed, hinf_norm.hpp).
#pragma once

#include <vector>

#include "microrov/lti/disk_margin.hpp"
#include "microrov/lti/feedback_loop.hpp"
#include "microrov/lti/hinf_norm.hpp"

namespace microrov::lti {

// Multiloop margin: the disk margin of all channels at once, and how it was established.
struct MultiloopMargin {
  DiskMargin margin;       // from the mu upper bound: alpha is a guaranteed (lower-bound) margin
  double mu_upper = 0.0;   // max over frequency of the mu upper bound (1 / alpha)
  double mu_lower = 0.0;   // spectral-radius lower bound at the same frequency
  // The peak over frequency is certified: with the scaling found at the worst frequency held
  // constant, the exact peak gain over all frequencies (Hamiltonian) is no larger. Otherwise the
  // peak is the best found by a dense grid with local refinement.
  bool certified = false;
};

struct LoopRobustness {
  bool stable = false;
  Eigen::VectorXcd poles;
  std::vector<DiskMargin> input_loop_at_a_time, output_loop_at_a_time;
  MultiloopMargin input_multiloop, output_multiloop;
  PeakGain sensitivity_peak{}, complementary_peak{}, control_peak{};  // of S_o, T_o, K S_o (Ms, Mt)
};

LoopRobustness robustness(const StateSpace& plant, const StateSpace& controller, double skew = 0.0);

// The multiloop margin of a square sensitivity S (closed loop stable).
MultiloopMargin multiloop_disk_margin(const StateSpace& sensitivity, double skew = 0.0);

}  // namespace microrov::lti
