#include "microrov/sysid/filter.hpp"

#include <cmath>
#include <stdexcept>

namespace microrov::sysid {

void filter(const Poly& b, const Poly& a, const double* x, double* y, std::size_t n) {
  if (a.empty() || a[0] == 0.0) throw std::invalid_argument("filter: a[0] must be non-zero");
  const double a0 = a[0];
  const std::size_t nb = b.size(), na = a.size();
  for (std::size_t t = 0; t < n; ++t) {
    double acc = 0.0;
    const std::size_t kb = std::min(nb, t + 1), ka = std::min(na, t + 1);
    for (std::size_t k = 0; k < kb; ++k) acc += b[k] * x[t - k];
    for (std::size_t k = 1; k < ka; ++k) acc -= a[k] * y[t - k];
    y[t] = acc / a0;
  }
}

std::vector<double> filter(const Poly& b, const Poly& a, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  filter(b, a, x.data(), y.data(), x.size());
  return y;
}

Poly conv(const Poly& a, const Poly& b) { return lti::polymul(a, b); }

namespace {
// Highest power with a non-zero coefficient: trailing zeros of a z^-1 polynomial are roots at
// infinity of z^n a(z^-1), i.e. no roots at all.
std::size_t effective_size(const Poly& a) {
  std::size_t n = a.size();
  while (n > 1 && a[n - 1] == 0.0) --n;
  return n;
}
}  // namespace

bool is_stable_z_inverse(const Poly& a) {
  const Poly p(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(effective_size(a)));
  if (p.size() <= 1) return true;
  for (const lti::Complex& r : lti::roots(p))
    if (!(std::abs(r) < 1.0)) return false;
  return true;
}

Poly polystab(const Poly& a) {
  if (a.empty() || a[0] == 0.0) throw std::invalid_argument("polystab: leading coefficient must be non-zero");
  const std::size_t n = effective_size(a);
  Poly p(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n));
  for (double& c : p) c /= a[0];
  if (p.size() <= 1) {
    Poly out(a.size(), 0.0);
    out[0] = 1.0;
    return out;
  }
  lti::Roots r = lti::roots(p);
  bool changed = false;
  constexpr double max_radius = 1.0 - 1e-7;
  for (lti::Complex& z : r) {
    const double m = std::abs(z);
    if (m > 1.0) {
      z = 1.0 / std::conj(z);
      changed = true;
    }
    if (std::abs(z) > max_radius) {
      z *= max_radius / std::abs(z);
      changed = true;
    }
  }
  if (changed) p = lti::poly(r);
  p.resize(a.size(), 0.0);  // keep the stored length (trailing zero coefficients)
  return p;
}

}  // namespace microrov::sysid
