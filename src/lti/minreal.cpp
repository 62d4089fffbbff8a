#include "microrov/lti/minreal.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace microrov::lti {

namespace {

// Orthonormal basis of the columns of m whose singular values exceed tol.
Eigen::MatrixXd orth(const Eigen::MatrixXd& m, double tol) {
  if (m.rows() == 0 || m.cols() == 0) return Eigen::MatrixXd(m.rows(), 0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU);
  Eigen::Index r = 0;
  while (r < svd.singularValues().size() && svd.singularValues()(r) > tol) ++r;
  return svd.matrixU().leftCols(r);
}

// Orthonormal basis of the smallest A-invariant subspace holding range(B), grown a block at a time
// (A Q_new orthogonalised twice against Q), which avoids the powers of A of the Krylov matrix.
Eigen::MatrixXd reachable_basis(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  constexpr double rel = 1e-9;
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd q = orth(b, rel * b.norm());
  Eigen::MatrixXd fresh = q;
  const double tol = rel * std::max(a.norm(), b.norm());
  while (fresh.cols() > 0 && q.cols() < n) {
    Eigen::MatrixXd v = a * fresh;
    for (int pass = 0; pass < 2; ++pass) v -= q * (q.transpose() * v);
    fresh = orth(v, tol);
    Eigen::MatrixXd grown(n, q.cols() + fresh.cols());
    grown << q, fresh;
    q = std::move(grown);
  }
  return q;
}

}  // namespace

StateSpace minreal(const StateSpace& sys) {
  if (sys.order() == 0) return sys;
  const Eigen::MatrixXd q = reachable_basis(sys.a, sys.b);
  const Eigen::MatrixXd a1 = q.transpose() * sys.a * q, b1 = q.transpose() * sys.b, c1 = sys.c * q;
  // The observable part: the reachable subspace of the dual (A', C').
  const Eigen::MatrixXd p = reachable_basis(a1.transpose(), c1.transpose());
  return StateSpace(p.transpose() * a1 * p, p.transpose() * b1, c1 * p, sys.d, sys.ts);
}


TransferFunction minreal(const TransferFunction& sys, double tol) {
  Roots z = zeros(sys);
  Roots p = poles(sys);
  if (z.empty() || p.empty()) return sys;
  bool cancelled = false;
  for (std::size_t i = 0; i < z.size();) {
    auto best = p.end();
    double best_d = 0.0;
    for (auto it = p.begin(); it != p.end(); ++it) {
      const double d = std::abs(*it - z[i]);
      if (d <= tol * std::max(1.0, std::abs(*it)) && (best == p.end() || d < best_d)) {
        best = it;
        best_d = d;
      }
    }
    if (best != p.end()) {
      p.erase(best);
      z.erase(z.begin() + static_cast<std::ptrdiff_t>(i));
      cancelled = true;
    } else {
      ++i;
    }
  }
  if (!cancelled) return sys;
  const double gain = sys.num().front();  // denominator is monic
  return make_tf_trimmed(polyscale(poly(z), gain), poly(p), sys.ts());
}

}  // namespace microrov::lti
