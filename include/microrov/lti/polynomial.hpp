// Real polynomials stored as coefficient vectors in descending powers, as MATLAB does:
// {1, 3, 2} is s^2 + 3 s + 2.
#pragma once

#include <complex>
#include <vector>

namespace microrov::lti {

using Poly = std::vector<double>;
using Complex = std::complex<double>;
using Roots = std::vector<Complex>;

// Horner evaluation at a real or complex point.
double polyval(const Poly& p, double x);
Complex polyval(const Poly& p, Complex x);

Poly polymul(const Poly& a, const Poly& b);
Poly polyadd(const Poly& a, const Poly& b);  // aligned at the constant term
Poly polyscale(const Poly& p, double k);
Poly polyder(const Poly& p);

// Leading coefficients with |c| <= rel_tol * max|c| removed; an all-zero polynomial becomes {0}.
Poly trim_leading(const Poly& p, double rel_tol = 0.0);

// Degree after trimming exact leading zeros; the zero polynomial has degree 0.
int degree(const Poly& p);

// Multiplicity of the root at 0: the number of trailing coefficients with |c| <= rel_tol * max|c|
// (exact z or s factors, and the round-off left where such factors were multiplied out). The
// leading coefficient is never counted; the zero polynomial has none.
std::size_t roots_at_origin(const Poly& p, double rel_tol = 0.0);

// Roots via the eigenvalues of the balanced companion matrix (MATLAB's roots).
// Leading zeros are ignored; trailing zeros give exact roots at 0.
Roots roots(const Poly& p);

// Monic polynomial with the given roots; complex roots must come in conjugate pairs.
Poly poly(const Roots& r);

// Coefficients of p(s) written as pe(s^2) + s * po(s^2) (even and odd parts), each in descending
// powers of s^2. Used to evaluate on the imaginary axis without complex arithmetic.
void even_odd_split(const Poly& p, Poly& even, Poly& odd);

}  // namespace microrov::lti
