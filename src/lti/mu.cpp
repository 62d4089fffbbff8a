#include "microrov/lti/mu.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace microrov::lti {

namespace {

constexpr double cap = 1e8;  // scalings beyond this change the bound by round-off only

double sigma_max(const Eigen::MatrixXcd& m) { return Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues()(0); }

double scaled_sigma_max(const Eigen::MatrixXcd& m, const Eigen::VectorXd& d) {
  return sigma_max(d.asDiagonal() * m * d.cwiseInverse().asDiagonal());
}

// 2 x 2: det(D M D^-1) = det M for every D, and sigma_max^2 = (F + sqrt(F^2 - 4 |det|^2)) / 2 grows
// with F = ||D M D^-1||_F^2 = |m11|^2 + |m22|^2 + |m12|^2 r + |m21|^2 / r (r = (d1/d2)^2), which is
// least at r = |m21| / |m12|.
MuBound mu_2x2(const Eigen::MatrixXcd& m) {
  const double a = std::abs(m(0, 0)), e = std::abs(m(1, 1)), b = std::abs(m(0, 1)), c = std::abs(m(1, 0));
  double ratio;  // d1 / d2
  if (b == 0.0 && c == 0.0) ratio = 1.0;
  else if (b == 0.0) ratio = cap;
  else if (c == 0.0) ratio = 1.0 / cap;
  else ratio = std::clamp(std::sqrt(c / b), 1.0 / cap, cap);
  const double f = a * a + e * e + b * b * ratio * ratio + c * c / (ratio * ratio);
  const double det = std::abs(m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0));
  const double disc = std::max(0.0, f * f - 4.0 * det * det);
  MuBound out;
  out.upper = std::sqrt(0.5 * (f + std::sqrt(disc)));
  out.scaling = Eigen::Vector2d(ratio, 1.0);
  return out;
}

// m x m: coordinate descent on x = log d (sigma_max(e^X M e^-X) is convex in X), each coordinate by
// golden-section search, from the Osborne-balanced start.
MuBound mu_general(const Eigen::MatrixXcd& m) {
  const Eigen::Index n = m.rows();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const Eigen::MatrixXd mag = m.cwiseAbs();
  for (int sweep = 0; sweep < 20; ++sweep) {  // Osborne: balance row and column norms of |M|
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
      double row = 0.0, col = 0.0;
      for (Eigen::Index j = 0; j < n; ++j)
        if (j != i) row += std::pow(mag(i, j) * std::exp(x(i) - x(j)), 2), col += std::pow(mag(j, i) * std::exp(x(j) - x(i)), 2);
      if (row > 0.0 && col > 0.0) x(i) += 0.25 * std::log(col / row);
    }
  }
  const double lim = std::log(cap);
  x = x.cwiseMax(-lim).cwiseMin(lim);
  auto value = [&](const Eigen::VectorXd& xs) { return scaled_sigma_max(m, xs.array().exp().matrix()); };
  double best = value(x);
  constexpr double phi = 0.6180339887498949;
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double before = best;
    for (Eigen::Index i = 0; i + 1 < n; ++i) {  // the last scaling stays 1
      double lo = -lim, hi = lim;
      Eigen::VectorXd t = x;
      auto at = [&](double v) { t(i) = v; return value(t); };
      double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo), f1 = at(x1), f2 = at(x2);
      while (hi - lo > 1e-9) {
        if (f1 <= f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = at(x1);
        else lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = at(x2);
      }
      const double xi = 0.5 * (lo + hi), fi = at(xi);
      if (fi < best) best = fi, x(i) = xi;
    }
    if (!(best < before * (1.0 - 1e-12))) break;
  }
  MuBound out;
  out.upper = best;
  out.scaling = (x.array() - x(n - 1)).exp().matrix();
  return out;
}

}  // namespace

MuBound mu_diagonal(const Eigen::MatrixXcd& m) {
  if (m.rows() != m.cols() || m.rows() == 0) throw std::invalid_argument("mu: the matrix must be square and non-empty");
  if (!m.allFinite()) throw std::invalid_argument("mu: the matrix has a non-finite entry");
  MuBound out;
  if (m.rows() == 1) {
    out.upper = std::abs(m(0, 0));
    out.scaling = Eigen::VectorXd::Ones(1);
  } else if (m.rows() == 2) {
    out = mu_2x2(m);
  } else {
    out = mu_general(m);
  }
  if (m.rows() == 2) {  // eigenvalues (tr +/- sqrt(tr^2 - 4 det)) / 2
    const std::complex<double> tr = m(0, 0) + m(1, 1), root = std::sqrt(tr * tr - 4.0 * (m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0)));
    out.lower = 0.5 * std::max(std::abs(tr + root), std::abs(tr - root));
  } else {
    out.lower = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(m, false).eigenvalues().cwiseAbs().maxCoeff();
  }
  out.lower = std::min(out.lower, out.upper);
  return out;
}

}  // namespace microrov::lti
