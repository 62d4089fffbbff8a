#include "response_evaluator.hpp"

#include <cmath>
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

Eigen::MatrixXcd ResponseEvaluator::at(Complex s) const {
  const Eigen::Index n = h_.rows();
  if (n == 0) return d_;
  Eigen::MatrixXcd m = (-h_).cast<Complex>();
  m.diagonal().array() += s;
  Eigen::MatrixXcd x = qb_;
  // m is upper Hessenberg: only row k + 1 has an entry below the diagonal in column k.
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(m(k + 1, k)) > std::abs(m(k, k))) {
      m.row(k).tail(n - k).swap(m.row(k + 1).tail(n - k));
      x.row(k).swap(x.row(k + 1));
    }
    if (m(k + 1, k) == Complex(0.0)) continue;
    const Complex f = m(k + 1, k) / m(k, k);
    m.row(k + 1).tail(n - k - 1) -= f * m.row(k).tail(n - k - 1);
    m(k + 1, k) = 0.0;
    x.row(k + 1) -= f * x.row(k);
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    if (k + 1 < n) x.row(k) -= m.row(k).tail(n - k - 1) * x.bottomRows(n - k - 1);
    x.row(k) /= m(k, k);
  }
  return cq_ * x + d_;
}

Eigen::MatrixXcd ResponseEvaluator::at_frequency(double w) const {
  return std::isinf(w) ? d_ : at(Complex(0.0, w));
}

}  // namespace microrov::lti::detail
