#include "ar.hpp"

#include <stdexcept>

namespace microrov::sysid::detail {

Poly ar_least_squares(const std::vector<double>& x, int order) {
  Poly l{1.0};
  if (order <= 0) return l;
  const auto n = static_cast<std::size_t>(order);
  if (x.size() < 2 * n + 2) throw std::invalid_argument("ar: too few samples for the order");
  const auto rows = static_cast<Eigen::Index>(x.size() - n);
  Eigen::MatrixXd phi(rows, order);
  for (Eigen::Index r = 0; r < rows; ++r)
    for (int k = 1; k <= order; ++k) phi(r, k - 1) = -x[n + static_cast<std::size_t>(r) - static_cast<std::size_t>(k)];
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(x.data() + n, rows);
  const Eigen::VectorXd th = phi.colPivHouseholderQr().solve(y);
  for (int k = 0; k < order; ++k) l.push_back(th(k));
  return l;
}

Poly ar_yule_walker(const double* x, std::size_t n, int order) {
  Poly l{1.0};
  if (order <= 0 || n == 0) return l;
  std::vector<double> r(static_cast<std::size_t>(order) + 1, 0.0);
  for (std::size_t k = 0; k < r.size() && k < n; ++k) {
    double s = 0.0;
    for (std::size_t t = k; t < n; ++t) s += x[t] * x[t - k];
    r[k] = s / static_cast<double>(n);
  }
  if (!(r[0] > 0.0)) return l;
  std::vector<double> a(r.size(), 0.0), prev;
  a[0] = 1.0;
  double err = r[0];
  for (std::size_t m = 1; m < r.size(); ++m) {
    double acc = r[m];
    for (std::size_t k = 1; k < m; ++k) acc += a[k] * r[m - k];
    const double kappa = -acc / err;
    prev = a;
    for (std::size_t k = 1; k < m; ++k) a[k] = prev[k] + kappa * prev[m - k];
    a[m] = kappa;
    err *= (1.0 - kappa * kappa);
    if (!(err > 0.0)) break;
  }
  return a;
}

}  // namespace microrov::sysid::detail
