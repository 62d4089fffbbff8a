// Discrete filtering with polynomials in ascending powers of z^-1, as MATLAB's filter and
// polystab: b = {b0, b1, ...} is b0 + b1 z^-1 + ...
#pragma once

#include <cstddef>
#include <vector>

#include "microrov/lti/polynomial.hpp"

namespace microrov::sysid {

using lti::Poly;

// y = (B(q)/A(q)) x from zero initial state (MATLAB's filter(b, a, x)). a[0] must be non-zero.
std::vector<double> filter(const Poly& b, const Poly& a, const std::vector<double>& x);
// The same on raw arrays of n samples; x and y must not overlap.
void filter(const Poly& b, const Poly& a, const double* x, double* y, std::size_t n);

// The monic polynomial in z^-1 with every root outside the unit circle reflected to 1/conj(z)
// (MATLAB's polystab); roots on the circle are pulled just inside (radius 1 - 1e-7). The
// magnitude response on the unit circle changes by the product of the reflected roots' moduli.
Poly polystab(const Poly& a);

// True when all roots of the z^-1 polynomial (the zeros of z^n a(z^-1)) lie strictly inside the
// unit circle.
bool is_stable_z_inverse(const Poly& a);

// Polynomial product (the same in either power convention).
Poly conv(const Poly& a, const Poly& b);

}  // namespace microrov::sysid
