#include "microrov/lti/state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace microrov::lti {

namespace {
void require_finite(const Eigen::MatrixXd& m, const char* name) {
  if (!m.allFinite()) throw std::invalid_argument(std::string("state-space matrix ") + name + " has a non-finite entry");
}

Poly characteristic_poly(const Eigen::MatrixXd& m) {
  if (m.rows() == 0) return {1.0};
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
  if (es.info() != Eigen::Success) throw std::runtime_error("ss2tf: eigenvalue iteration did not converge");
  Roots r(es.eigenvalues().data(), es.eigenvalues().data() + es.eigenvalues().size());
  return poly(r);
}
}  // namespace

StateSpace::StateSpace(Eigen::MatrixXd a_, Eigen::MatrixXd b_, Eigen::MatrixXd c_, Eigen::MatrixXd d_, double ts_)
    : a(std::move(a_)), b(std::move(b_)), c(std::move(c_)), d(std::move(d_)), ts(ts_) {
  if (a.rows() != a.cols()) throw std::invalid_argument("state-space matrix A must be square");
  if (b.rows() != a.rows()) throw std::invalid_argument("state-space matrix B must have as many rows as A");
  if (c.cols() != a.cols()) throw std::invalid_argument("state-space matrix C must have as many columns as A");
  if (d.rows() != c.rows() || d.cols() != b.cols())
    throw std::invalid_argument("state-space matrix D must be outputs x inputs");
  require_finite(a, "A");
  require_finite(b, "B");
  require_finite(c, "C");
  require_finite(d, "D");
  if (!(ts >= 0.0) || !std::isfinite(ts)) throw std::invalid_argument("sample time must be 0 or positive");
}

Eigen::VectorXcd poles(const StateSpace& sys) {
  if (sys.order() == 0) return {};
  Eigen::EigenSolver<Eigen::MatrixXd> es(sys.a, false);
  if (es.info() != Eigen::Success) throw std::runtime_error("poles: eigenvalue iteration did not converge");
  return es.eigenvalues();
}

bool is_stable(const Eigen::VectorXcd& poles, bool discrete) {
  for (const Complex& p : poles)
    if (discrete ? !(std::abs(p) < 1.0) : !(p.real() < 0.0)) return false;
  return true;
}

bool is_stable(const StateSpace& sys) { return is_stable(poles(sys), sys.is_discrete()); }

StateSpace tf2ss(const TransferFunction& sys) {
  if (!sys.is_proper()) throw std::invalid_argument("tf2ss: model is improper (more zeros than poles)");
  const Poly& den = sys.den();  // monic
  const auto n = static_cast<Eigen::Index>(den.size() - 1);
  // Numerator aligned to the denominator's length.
  Poly num(den.size(), 0.0);
  const Poly& nn = sys.num();
  for (std::size_t i = 0; i < nn.size(); ++i) num[den.size() - nn.size() + i] = nn[i];
  const double d0 = num[0];
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n), b = Eigen::MatrixXd::Zero(n, 1), c(1, n), d(1, 1);
  for (Eigen::Index j = 0; j < n; ++j) {
    a(0, j) = -den[static_cast<std::size_t>(j + 1)];
    c(0, j) = num[static_cast<std::size_t>(j + 1)] - d0 * den[static_cast<std::size_t>(j + 1)];
  }
  for (Eigen::Index i = 1; i < n; ++i) a(i, i - 1) = 1.0;
  if (n > 0) b(0, 0) = 1.0;
  d(0, 0) = d0;
  return StateSpace(a, b, c, d, sys.ts());
}

TransferFunction ss2tf(const StateSpace& sys) {
  if (sys.inputs() != 1 || sys.outputs() != 1) throw std::invalid_argument("ss2tf: model must be SISO");
  const Poly den = characteristic_poly(sys.a);
  const Poly p_abc = characteristic_poly(sys.a - sys.b * sys.c);
  Poly num = polyadd(p_abc, polyscale(den, sys.d(0, 0) - 1.0));
  // The subtraction leaves round-off of the size of the characteristic polynomials' coefficients
  // in place of the exact zeros of the leading terms; drop it before it becomes spurious zeros.
  double scale = 0.0;
  for (std::size_t i = 0; i < den.size(); ++i) scale = std::max({scale, std::abs(den[i]), std::abs(p_abc[i])});
  const double tol = 1e3 * std::numeric_limits<double>::epsilon() * scale * (1.0 + std::abs(sys.d(0, 0)));
  std::size_t lead = 0;
  while (lead + 1 < num.size() && std::abs(num[lead]) <= tol) ++lead;
  num.erase(num.begin(), num.begin() + static_cast<std::ptrdiff_t>(lead));
  return make_tf_trimmed(num, den, sys.ts);
}

}  // namespace microrov::lti
