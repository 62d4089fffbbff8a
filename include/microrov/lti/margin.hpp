// Gain and phase margins of an open loop L (unity negative feedback), as MATLAB's margin and
// allmargin. Crossings are found exactly as roots of polynomials in w^2, for a discrete loop in
// its u-plane image (z = (1 + u)/(1 - u), formed with compensated arithmetic so that fast sampling
// loses no digits), so every crossing is listed and none is missed between grid points; loops with
// integrators (a PI controller) are handled because nothing is evaluated at w = 0 unless finite.
#pragma once

#include <optional>
#include <vector>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

struct GainMargin {
  double w;         // phase-crossover frequency, rad/s: L(jw) is real and negative
  double gain;      // 1 / |L(jw)|
  double gain_db;   // 20 log10(gain)
};

struct PhaseMargin {
  double w;          // gain-crossover frequency, rad/s: |L(jw)| = 1
  double phase_deg;  // 180 + angle L(jw), wrapped to (-180, 180]
};

struct Margins {
  // The smallest margins (closest to instability: least |dB| and least |degrees|), +inf when the
  // loop has no crossing of that kind, with their frequencies (MATLAB's wcg and wcp).
  double gain_margin;
  double gain_margin_db;
  std::optional<double> wcg;
  double phase_margin_deg;
  std::optional<double> wcp;
  std::vector<GainMargin> gain_margins;    // every phase crossover, by frequency
  std::vector<PhaseMargin> phase_margins;  // every gain crossover, by frequency
  bool closed_loop_stable;                 // poles of L/(1+L)
};

Margins margin(const TransferFunction& loop);

}  // namespace microrov::lti
