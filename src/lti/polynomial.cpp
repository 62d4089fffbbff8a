#include "microrov/lti/polynomial.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace microrov::lti {

double polyval(const Poly& p, double x) {
  double acc = 0.0;
  for (double c : p) acc = acc * x + c;
  return acc;
}

Complex polyval(const Poly& p, Complex x) {
  Complex acc = 0.0;
  for (double c : p) acc = acc * x + c;
  return acc;
}

Poly polymul(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

Poly polyadd(const Poly& a, const Poly& b) {
  const std::size_t n = std::max(a.size(), b.size());
  Poly r(n, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) r[n - a.size() + i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[n - b.size() + i] += b[i];
  return r;
}

Poly polyscale(const Poly& p, double k) {
  Poly r(p);
  for (double& c : r) c *= k;
  return r;
}

Poly polyder(const Poly& p) {
  if (p.size() <= 1) return {0.0};
  Poly r(p.size() - 1);
  const std::size_t n = p.size() - 1;
  for (std::size_t i = 0; i < n; ++i) r[i] = p[i] * static_cast<double>(n - i);
  return r;
}

Poly trim_leading(const Poly& p, double rel_tol) {
  double scale = 0.0;
  for (double c : p) scale = std::max(scale, std::abs(c));
  const double tol = rel_tol * scale;
  std::size_t first = 0;
  while (first < p.size() && std::abs(p[first]) <= tol) ++first;
  if (first == p.size()) return {0.0};
  return Poly(p.begin() + static_cast<std::ptrdiff_t>(first), p.end());
}

int degree(const Poly& p) { return static_cast<int>(trim_leading(p).size()) - 1; }

std::size_t roots_at_origin(const Poly& p_in, double rel_tol) {
  const Poly p = trim_leading(p_in);
  double scale = 0.0;
  for (double c : p) scale = std::max(scale, std::abs(c));
  if (scale == 0.0) return 0;
  const double tol = rel_tol * scale;
  std::size_t k = 0;
  while (k + 1 < p.size() && std::abs(p[p.size() - 1 - k]) <= tol) ++k;
  return k;
}

namespace {

// Parlett–Reinsch balancing by powers of two: the eigenvalues are unchanged, their accuracy for
// companion matrices (whose entries can span many decades) improves a lot.
void balance(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  constexpr double radix = 2.0;
  bool converged = false;
  while (!converged) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(a(j, i));
        r += std::abs(a(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      const double s = c + r;
      double g = r / radix;
      while (c < g) {
        f *= radix;
        c *= radix * radix;
      }
      g = r * radix;
      while (c > g) {
        f /= radix;
        c /= radix * radix;
      }
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
}

}  // namespace

Roots roots(const Poly& p_in) {
  for (double c : p_in)
    if (!std::isfinite(c)) throw std::invalid_argument("roots: polynomial has a non-finite coefficient");
  Poly p = trim_leading(p_in);
  std::size_t zeros_at_origin = 0;
  while (p.size() > 1 && p.back() == 0.0) {
    p.pop_back();
    ++zeros_at_origin;
  }
  Roots r;
  const std::size_t n = p.size() - 1;
  if (n == 1) {
    r.emplace_back(-p[1] / p[0], 0.0);
  } else if (n > 1) {
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j) c(0, static_cast<Eigen::Index>(j)) = -p[j + 1] / p[0];
    for (std::size_t i = 1; i < n; ++i) c(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i - 1)) = 1.0;
    balance(c);
    Eigen::EigenSolver<Eigen::MatrixXd> es(c, false);
    if (es.info() != Eigen::Success) throw std::runtime_error("roots: eigenvalue iteration did not converge");
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) r.push_back(es.eigenvalues()[i]);
  }
  r.insert(r.end(), zeros_at_origin, Complex(0.0, 0.0));
  return r;
}

Poly poly(const Roots& r) {
  std::vector<Complex> c{Complex(1.0, 0.0)};
  for (const Complex& root : r) {
    c.push_back(0.0);
    for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= root * c[i - 1];
  }
  Poly out(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out[i] = c[i].real();
  return out;
}

void even_odd_split(const Poly& p, Poly& even, Poly& odd) {
  even.clear();
  odd.clear();
  // Walk from the constant term upwards: power k goes to even (k even) or odd (k odd) at k/2.
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double c = p[n - 1 - k];
    if (k % 2 == 0) even.insert(even.begin(), c);
    else odd.insert(odd.begin(), c);
  }
  if (even.empty()) even = {0.0};
  if (odd.empty()) odd = {0.0};
}

}  // namespace microrov::lti
