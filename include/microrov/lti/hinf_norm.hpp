// The peak gain of a model over frequency, computed rather than sampled: the largest singular
// value of G(jw) (G(exp(jw Ts)) when discrete) over all w, found by the Hamiltonian level-set
// iteration of Bruinsma and Steinbuch (1990): a level g is exceeded at some frequency iff a
// Hamiltonian matrix built from (A, B, C, D, g) has imaginary-axis eigenvalues, and those
// eigenvalues bracket the frequencies where it is exceeded. A coarse grid only seeds the iteration,
// so a narrow resonance between grid points is never missed. Discrete models are mapped to the
// continuous domain by the bilinear transform, which keeps the peak and warps the frequency.
// As MATLAB's getPeakGain (L-infinity norm) and hinfnorm (H-infinity norm), Octave's norm(sys, inf).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "microrov/lti/state_space.hpp"

namespace microrov::lti {

struct PeakGain {
  double value;      // sup over w of the largest singular value; +inf with a pole on the stability boundary
  double frequency;  // rad/s where it is attained: 0 for DC, +inf when approached as w grows without bound
                     // (continuous models; a discrete model's highest frequency is pi / Ts)
};

// The L-infinity norm: the peak gain of any model without poles on the imaginary axis (unit circle).
// tol is relative: the true peak is below value * (1 + 2 tol).
PeakGain peak_gain(const StateSpace& sys, double tol = 1e-10);

// The H-infinity norm: the peak gain of a stable model, +inf (frequency NaN) for an unstable one.
PeakGain hinfnorm(const StateSpace& sys, double tol = 1e-10);

// G(jw) (continuous) or G(exp(jw Ts)) (discrete), outputs x inputs.
Eigen::MatrixXcd freqresp(const StateSpace& sys, double w);

// The singular values of G at each frequency, largest first (MATLAB's sigma).
std::vector<Eigen::VectorXd> sigma(const StateSpace& sys, const std::vector<double>& w);

// The continuous model G_c(s) = G((1 + s) / (1 - s)) of a discrete one: G_c(j tan(w Ts / 2)) equals
// G(exp(jw Ts)). Needs no eigenvalue of A at -1.
StateSpace bilinear_to_continuous(const StateSpace& sys);

}  // namespace microrov::lti
