// SISO transfer function num/den, continuous (in s) or discrete (in z, with a sample time).
#pragma once

#include <string>

#include "microrov/lti/polynomial.hpp"

namespace microrov::lti {

class TransferFunction {
 public:
  // num and den in descending powers of s (ts == 0) or of z (ts > 0). The denominator must be
  // non-empty, finite and have a non-zero leading coefficient; it is stored monic (num scaled
  // alike). Leading zeros of the numerator are dropped. Throws std::invalid_argument otherwise.
  TransferFunction(Poly num, Poly den, double ts = 0.0);

  // A static gain. (A named factory: a constructor taking two doubles would capture calls such
  // as TransferFunction({1.0}, {2.0}) meant as polynomials.)
  static TransferFunction gain(double k, double ts = 0.0) { return TransferFunction(Poly{k}, Poly{1.0}, ts); }

  // B(z^-1) / A(z^-1) in ascending powers of z^-1, as MATLAB's filter() and System Identification
  // Toolbox store discrete models (b = {0, b1, b2} carries one sample of delay).
  static TransferFunction from_z_inverse(const Poly& b, const Poly& a, double ts);

  const Poly& num() const { return num_; }
  const Poly& den() const { return den_; }
  double ts() const { return ts_; }
  bool is_discrete() const { return ts_ > 0.0; }

  // Numerator and denominator in ascending powers of z^-1 with equal length (discrete only).
  Poly num_z_inverse() const;
  Poly den_z_inverse() const;

  int order() const { return static_cast<int>(den_.size()) - 1; }
  int relative_degree() const { return order() - (static_cast<int>(num_.size()) - 1); }
  bool is_proper() const { return relative_degree() >= 0; }
  bool is_strictly_proper() const { return relative_degree() > 0; }

  // Value at s (or z).
  Complex operator()(Complex x) const { return polyval(num_, x) / polyval(den_, x); }

  // Human-readable form, e.g. "(0.001124 s + 0.0007853) / (s^2 + 0.4956 s + 0.1273)".
  std::string to_string() const;

 private:
  struct Trusted {};
  TransferFunction(Trusted, Poly num, Poly den, double ts);
  friend TransferFunction make_tf_trimmed(Poly num, Poly den, double ts);

  Poly num_;
  Poly den_;
  double ts_;
};

// Builds a transfer function from the results of polynomial algebra: leading coefficients that
// vanish relative to the largest one (round-off of exact cancellations) are trimmed first.
TransferFunction make_tf_trimmed(Poly num, Poly den, double ts);

Roots poles(const TransferFunction& sys);
Roots zeros(const TransferFunction& sys);

// Steady-state gain: G(0) for continuous, G(1) for discrete models; +/-inf where the denominator
// vanishes there (an integrator), as MATLAB's dcgain.
double dcgain(const TransferFunction& sys);

// Asymptotically stable: all poles in the open left half-plane (continuous) or strictly inside the
// unit circle (discrete).
bool is_stable(const TransferFunction& sys);

// Relative coefficient mismatch of a = Na/Da and b = Nb/Db (denominators monic):
// max|Na Db - Nb Da| over the larger of max|Na| max|Db| and max|Nb| max|Da|; 0 when both are zero.
// A common factor does not count, so a model with a cancelling pole-zero pair (d2c's added state)
// matches the model without it.
double coefficient_mismatch(const TransferFunction& a, const TransferFunction& b);

// Throws std::invalid_argument unless both have the same sample time (0 for continuous).
void require_same_ts(const TransferFunction& a, const TransferFunction& b, const char* what);

}  // namespace microrov::lti
