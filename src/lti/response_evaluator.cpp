#include "response_evaluator.hpp"

#include <cmath>
#include <algorithm>
#include <utility>

#include <Eigen/Eigenvalues>

namespace microrov::lti::detail {

ResponseEvaluator::ResponseEvaluator(const StateSpace& sys) : d_(sys.d.cast<Complex>()) {
  if (sys.order() == 0) return;
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(sys.a);
  h_ = hd.matrixH();
  const Eigen::MatrixXd q = hd.matrixQ();
  qb_ = (q.transpose() * sys.b).cast<Complex>();
  cq_ = (sys.c * q).cast<Complex>();
}

const Eigen::MatrixXcd& ResponseEvaluator::at(Complex s) {
  const Eigen::Index n = h_.rows(), m = qb_.cols();
  if (n == 0) return g_ = d_;
  m_.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i <= std::min(j + 1, n - 1); ++i) m_(i, j) = -h_(i, j);
  m_.diagonal().array() += s;
  x_ = qb_;
  // m_ is upper Hessenberg: only row k + 1 has an entry below the diagonal in column k.
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::norm(m_(k + 1, k)) > std::norm(m_(k, k))) {
      for (Eigen::Index j = k; j < n; ++j) std::swap(m_(k, j), m_(k + 1, j));
      for (Eigen::Index j = 0; j < m; ++j) std::swap(x_(k, j), x_(k + 1, j));
    }
    if (m_(k + 1, k) == Complex(0.0)) continue;
    const Complex f = m_(k + 1, k) / m_(k, k);
    for (Eigen::Index j = k + 1; j < n; ++j) m_(k + 1, j) -= f * m_(k, j);
    for (Eigen::Index j = 0; j < m; ++j) x_(k + 1, j) -= f * x_(k, j);
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    const Complex inv = 1.0 / m_(k, k);
    for (Eigen::Index j = 0; j < m; ++j) {
      Complex v = x_(k, j);
      for (Eigen::Index i = k + 1; i < n; ++i) v -= m_(k, i) * x_(i, j);
      x_(k, j) = v * inv;
    }
  }
  g_.noalias() = cq_ * x_;
  g_ += d_;
  return g_;
}

const Eigen::MatrixXcd& ResponseEvaluator::at_frequency(double w) { return std::isinf(w) ? (g_ = d_) : at(Complex(0.0, w)); }

}  // namespace microrov::lti::detail
