// Frequency response: G(jw) for continuous models, G(exp(jwTs)) for discrete ones.
#pragma once

#include <vector>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

std::vector<Complex> freqresp(const TransferFunction& sys, const std::vector<double>& w);

struct Bode {
  std::vector<double> w;          // rad/s
  std::vector<double> magnitude;  // absolute
  std::vector<double> magnitude_db;
  std::vector<double> phase_deg;  // unwrapped (continuous across the grid), as MATLAB's bode
};

// With an empty w, a log-spaced grid two decades either side of the poles' and zeros'
// natural frequencies (capped at the Nyquist frequency for discrete models).
Bode bode(const TransferFunction& sys, std::vector<double> w = {});

// n points log-spaced from 10^lo to 10^hi.
std::vector<double> logspace(double lo, double hi, std::size_t n);

}  // namespace microrov::lti
