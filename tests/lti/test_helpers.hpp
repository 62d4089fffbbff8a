#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

#include "microrov/lti/polynomial.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti::testing {

// Sorts roots by real part, then imaginary part, for comparison with expected lists.
inline Roots sorted(Roots r) {
  std::sort(r.begin(), r.end(), [](const Complex& a, const Complex& b) {
    if (std::abs(a.real() - b.real()) > 1e-9 * std::max(1.0, std::abs(a.real()))) return a.real() < b.real();
    return a.imag() < b.imag();
  });
  return r;
}

inline void expect_roots_near(Roots actual, Roots expected, double tol) {
  ASSERT_EQ(actual.size(), expected.size());
  actual = sorted(actual);
  expected = sorted(expected);
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual[i].real(), expected[i].real(), tol) << "root " << i;
    EXPECT_NEAR(actual[i].imag(), expected[i].imag(), tol) << "root " << i;
  }
}

// Two models are the same transfer function if they agree at a spread of complex points.
inline void expect_same_response(const TransferFunction& a, const TransferFunction& b, double rel_tol) {
  ASSERT_EQ(a.ts(), b.ts());
  const Complex pts[] = {{0.3, 0.1}, {0.0, 0.7}, {1.3, -0.4}, {-0.2, 2.5}, {0.0, 5.0}, {2.0, 0.0}};
  for (const Complex& x : pts) {
    const Complex ya = a(x), yb = b(x);
    EXPECT_LE(std::abs(ya - yb), rel_tol * std::max(1e-12, std::abs(yb))) << "at " << x << ": " << ya << " vs " << yb;
  }
}

}  // namespace microrov::lti::testing
