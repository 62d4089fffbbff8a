#include "microrov/lti/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace microrov::lti {

namespace {

void require_finite(const Poly& p, const char* what) {
  for (double c : p)
    if (!std::isfinite(c)) throw std::invalid_argument(std::string(what) + " has a non-finite coefficient");
}

void require_ts(double ts) {
  if (!std::isfinite(ts) || ts < 0.0)
    throw std::invalid_argument("sample time must be 0 (continuous) or a positive number of seconds");
}

void make_monic(Poly& num, Poly& den) {
  const double lead = den.front();
  if (lead == 1.0) return;
  for (double& c : num) c /= lead;
  for (double& c : den) c /= lead;
}

}  // namespace

TransferFunction::TransferFunction(Poly num, Poly den, double ts) : ts_(ts) {
  if (num.empty()) throw std::invalid_argument("numerator is empty");
  if (den.empty()) throw std::invalid_argument("denominator is empty");
  require_finite(num, "numerator");
  require_finite(den, "denominator");
  require_ts(ts);
  if (den.front() == 0.0) throw std::invalid_argument("denominator has a zero leading coefficient");
  num_ = trim_leading(num);
  den_ = std::move(den);
  make_monic(num_, den_);
}

TransferFunction::TransferFunction(Trusted, Poly num, Poly den, double ts)
    : num_(std::move(num)), den_(std::move(den)), ts_(ts) {
  make_monic(num_, den_);
}

TransferFunction make_tf_trimmed(Poly num, Poly den, double ts) {
  // Relative tolerance of a few ulps of the largest coefficient: only round-off is removed.
  constexpr double tol = 64 * std::numeric_limits<double>::epsilon();
  Poly d = trim_leading(den, tol);
  if (d.size() == 1 && d[0] == 0.0) throw std::invalid_argument("denominator is identically zero");
  return TransferFunction(TransferFunction::Trusted{}, trim_leading(num, tol), std::move(d), ts);
}

TransferFunction TransferFunction::from_z_inverse(const Poly& b, const Poly& a, double ts) {
  if (!(ts > 0.0)) throw std::invalid_argument("a model in z^-1 needs a positive sample time");
  if (a.empty() || a.front() == 0.0) throw std::invalid_argument("A(z^-1) must start with a non-zero coefficient");
  if (b.empty()) throw std::invalid_argument("B(z^-1) is empty");
  // Multiplying B(z^-1)/A(z^-1) by z^n / z^n with n the larger length - 1 gives polynomials in z.
  const std::size_t n = std::max(a.size(), b.size());
  Poly num(b), den(a);
  num.resize(n, 0.0);
  den.resize(n, 0.0);
  return TransferFunction(std::move(num), std::move(den), ts);
}

namespace {
Poly as_z_inverse(const Poly& p, std::size_t order) {
  // p(z) of degree d, divided by z^order: coefficient of z^-k is p's coefficient of z^(order-k).
  Poly r(order + 1, 0.0);
  const std::size_t d = p.size() - 1;
  for (std::size_t i = 0; i < p.size(); ++i) r[order - (d - i)] = p[i];
  return r;
}
}  // namespace

Poly TransferFunction::num_z_inverse() const {
  if (!is_discrete()) throw std::logic_error("num_z_inverse: model is continuous");
  const std::size_t n = std::max(num_.size(), den_.size()) - 1;
  return as_z_inverse(num_, n);
}

Poly TransferFunction::den_z_inverse() const {
  if (!is_discrete()) throw std::logic_error("den_z_inverse: model is continuous");
  const std::size_t n = std::max(num_.size(), den_.size()) - 1;
  return as_z_inverse(den_, n);
}

namespace {
std::string poly_to_string(const Poly& p, char var) {
  std::ostringstream os;
  os.precision(6);
  const std::size_t n = p.size() - 1;
  bool first = true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double c = p[i];
    const std::size_t power = n - i;
    if (c == 0.0 && !(first && i == n)) continue;
    if (!first) {
      os << (c < 0 ? " - " : " + ");
      c = std::abs(c);
    }
    const bool unit = std::abs(c) == 1.0 && power > 0;
    if (unit) {
      if (c < 0) os << "-";
    } else {
      os << c;
      if (power > 0) os << " ";
    }
    if (power >= 1) os << var;
    if (power >= 2) os << "^" << power;
    first = false;
  }
  return os.str();
}
}  // namespace

std::string TransferFunction::to_string() const {
  const char var = is_discrete() ? 'z' : 's';
  std::ostringstream os;
  os << '(' << poly_to_string(num_, var) << ") / (" << poly_to_string(den_, var) << ')';
  if (is_discrete()) os << ", Ts = " << ts_ << " s";
  return os.str();
}

Roots poles(const TransferFunction& sys) { return roots(sys.den()); }

Roots zeros(const TransferFunction& sys) {
  if (sys.num().size() == 1) return {};
  return roots(sys.num());
}

double dcgain(const TransferFunction& sys) {
  const double x = sys.is_discrete() ? 1.0 : 0.0;
  Poly num = sys.num(), den = sys.den();
  double n = polyval(num, x), d = polyval(den, x);
  // A common factor (s - x) left in the model gives 0/0: take the limit (l'Hopital).
  while (n == 0.0 && d == 0.0 && den.size() > 1) {
    num = polyder(num);
    den = polyder(den);
    n = polyval(num, x);
    d = polyval(den, x);
  }
  if (d == 0.0) {
    if (n == 0.0) return 0.0;
    return n > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  }
  return n / d;
}

bool is_stable(const TransferFunction& sys) {
  for (const Complex& p : poles(sys)) {
    if (sys.is_discrete() ? std::abs(p) >= 1.0 : p.real() >= 0.0) return false;
  }
  return true;
}

double coefficient_mismatch(const TransferFunction& a, const TransferFunction& b) {
  auto max_abs = [](const Poly& p) {
    double m = 0.0;
    for (double c : p) m = std::max(m, std::abs(c));
    return m;
  };
  const Poly diff = polyadd(polymul(a.num(), b.den()), polyscale(polymul(b.num(), a.den()), -1.0));
  const double scale = std::max(max_abs(a.num()) * max_abs(b.den()), max_abs(b.num()) * max_abs(a.den()));
  return scale == 0.0 ? 0.0 : max_abs(diff) / scale;
}

void require_same_ts(const TransferFunction& a, const TransferFunction& b, const char* what) {
  if (a.ts() != b.ts())
    throw std::invalid_argument(std::string(what) + ": models have different sample times");
}

}  // namespace microrov::lti
