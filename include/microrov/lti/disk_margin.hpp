// Disk margins (Seiler, Packard and Gahinet, "An Introduction to Disk Margins", IEEE Control
// Systems Magazine 40(5), 2020; MATLAB's diskmargin). The loop L tolerates every multiplicative
// factor f in the disk D(alpha, sigma) = {(1 + (1 - sigma) d / 2) / (1 - (1 + sigma) d / 2) : |d| < alpha}
// — simultaneous gain and phase variations — for alpha below
//   alpha_max = 1 / || S + (sigma - 1) / 2 ||_inf,   S = 1 / (1 + L),
// computed exactly (hinf_norm.hpp). The skew sigma biases the disk towards gain increase
// (sigma > 0) or decrease (sigma < 0); sigma = 0, the default, is the balanced disk
// (alpha = 2 / ||S - T||_inf). The gain and phase margins follow from the disk.
#pragma once

#include <optional>

#include "microrov/lti/state_space.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

struct DiskMargin {
  double alpha = 0.0;             // the disk margin; 0 when the closed loop is unstable
  double skew = 0.0;
  double gain_margin_low = 1.0;   // the disk's real interval [low, high] (factors): MATLAB's GainMargin;
  double gain_margin_high = 1.0;  //   low >= 0, high = +inf when the disk reaches infinite gain
  double phase_margin_deg = 0.0;  // +/- this many degrees (MATLAB's PhaseMargin = [-pm, pm])
  std::optional<double> frequency;  // rad/s where the disk touches instability (+inf: as w grows
                                    // without bound); none when the closed loop is unstable
  double gain_margin_low_db() const;   // 20 log10(low): -inf when low = 0
  double gain_margin_high_db() const;  // +inf when high is
};

// The gain and phase margins that a disk of size alpha and skew sigma guarantees.
DiskMargin disk_margin_of(double alpha, double skew = 0.0);

// Disk margin of the SISO loop L in unity negative feedback (continuous or discrete).
DiskMargin diskmargin(const TransferFunction& loop, double skew = 0.0);

// Disk margin from a SISO sensitivity S (the response at one loop-breaking point with every other
// loop closed), given as a state-space model of the stable closed loop.
DiskMargin diskmargin_from_sensitivity(const StateSpace& sensitivity, double skew = 0.0);

}  // namespace microrov::lti
