#include "regression.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace microrov::sysid::detail {

std::size_t arx_start(int na, const std::vector<int>& nb, const std::vector<int>& nk) {
  int n0 = na;
  for (std::size_t i = 0; i < nb.size(); ++i) n0 = std::max(n0, nk[i] + nb[i] - 1);
  return static_cast<std::size_t>(std::max(n0, 0));
}

Eigen::MatrixXd arx_regressors(const std::vector<double>& y, const std::vector<std::vector<double>>& u, int na,
                               const std::vector<int>& nb, const std::vector<int>& nk, std::size_t n0, Eigen::Index extra_cols) {
  const std::size_t n = y.size();
  Eigen::Index d = na;
  for (int v : nb) d += v;
  const auto rows = static_cast<Eigen::Index>(n - n0);
  Eigen::MatrixXd phi(rows, d + extra_cols);
  Eigen::Index col = 0;
  for (int k = 1; k <= na; ++k, ++col) {
    const double* src = y.data() + n0 - static_cast<std::size_t>(k);
    double* dst = phi.col(col).data();
    for (Eigen::Index r = 0; r < rows; ++r) dst[r] = -src[r];
  }
  for (std::size_t i = 0; i < u.size(); ++i)
    for (int k = 0; k < nb[i]; ++k, ++col) {
      const double* src = u[i].data() + n0 - static_cast<std::size_t>(nk[i] + k);
      std::copy(src, src + rows, phi.col(col).data());
    }
  return phi;
}

Eigen::VectorXd ls_normal(const Eigen::MatrixXd& phi, const Eigen::VectorXd& y, const std::string& where, const std::string& label) {
  const Eigen::Index d = phi.cols();
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(d, d);
  g.selfadjointView<Eigen::Lower>().rankUpdate(phi.transpose());
  g = g.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd rhs = phi.transpose() * y;
  Eigen::VectorXd s = g.diagonal().cwiseSqrt();
  for (Eigen::Index j = 0; j < d; ++j)
    if (!(s(j) > 0.0)) throw DataError(where + "the data do not determine " + label + ": a regressor is identically zero");
  const Eigen::MatrixXd gs = s.cwiseInverse().asDiagonal() * g * s.cwiseInverse().asDiagonal();
  Eigen::LDLT<Eigen::MatrixXd> ldlt(gs);
  const Eigen::VectorXd dd = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(dd.minCoeff() > 1e-13 * dd.maxCoeff()))
    throw DataError(where + "the data do not determine " + label +
                    ": the regressors are linearly dependent (input not persistently exciting, or orders too high)");
  return ldlt.solve(rhs.cwiseQuotient(s)).cwiseQuotient(s);
}

void check_orders(int na, const std::vector<int>& nb, int nc, const std::vector<int>& nk, const std::string& what) {
  if (na < 0) throw std::invalid_argument(what + ": na must be >= 0");
  if (nc < 0) throw std::invalid_argument(what + ": nc must be >= 0");
  if (nb.empty()) throw std::invalid_argument(what + ": at least one input is required");
  if (nb.size() != nk.size()) throw std::invalid_argument(what + ": one nb and one nk per input are required");
  for (std::size_t i = 0; i < nb.size(); ++i) {
    if (nb[i] < 1) throw std::invalid_argument(what + ": nb must be >= 1 (the number of B coefficients)");
    if (nk[i] < 0) throw std::invalid_argument(what + ": nk must be >= 0");
    if (nb[i] > 200 || nk[i] > 10000 || na > 200 || nc > 200)
      throw std::invalid_argument(what + ": orders above 200 (or a delay above 10000 samples) are not supported");
  }
}

void check_data(const IdData& data, std::size_t inputs, std::size_t n0, std::size_t d, const std::string& label) {
  data.validate();
  if (data.inputs() != inputs)
    throw DataError(data.where() + label + " has " + std::to_string(inputs) + " input(s), the data " +
                    std::to_string(data.inputs()));
  const std::size_t need = n0 + d + 2;
  if (data.size() < need)
    throw DataError(data.where() + std::to_string(data.size()) + " samples are too few for " + label + ": " +
                    std::to_string(d) + " parameters need at least " + std::to_string(need) + " samples" +
                    (n0 > 0 ? " (the first " + std::to_string(n0) + " serve as initial conditions)" : std::string()));
  require_excitation(data);
}

Eigen::VectorXd tail(const std::vector<double>& x, std::size_t n0) {
  return Eigen::Map<const Eigen::VectorXd>(x.data() + n0, static_cast<Eigen::Index>(x.size() - n0));
}

double prediction_fit(const Eigen::VectorXd& y, const Eigen::VectorXd& eps) {
  const double den = (y.array() - y.mean()).matrix().norm();
  if (!(den > 0.0)) return 0.0;
  return 100.0 * (1.0 - eps.norm() / den);
}

}  // namespace microrov::sysid::detail

namespace microrov::sysid::detail {

Eigen::VectorXd iv_solve(const Eigen::MatrixXd& z, const Eigen::MatrixXd& phi, const Eigen::VectorXd& y, const std::string& where,
                         const std::string& label) {
  return iv_solve_system(z.transpose() * phi, z.transpose() * y, z.colwise().norm().transpose(),
                         phi.colwise().norm().transpose(), where, label);
}

Eigen::VectorXd iv_solve_system(const Eigen::MatrixXd& m, const Eigen::VectorXd& rhs, Eigen::VectorXd rs, Eigen::VectorXd cs,
                                const std::string& where, const std::string& label) {
  // Equilibrate rows and columns: regressors of y and u can differ by orders of magnitude.
  for (Eigen::Index j = 0; j < rs.size(); ++j) {
    if (!(rs(j) > 0.0)) rs(j) = 1.0;
    if (!(cs(j) > 0.0)) cs(j) = 1.0;
  }
  const Eigen::MatrixXd ms = rs.cwiseInverse().asDiagonal() * m * cs.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(ms);
  qr.setThreshold(1e-10);
  if (qr.rank() < ms.cols())
    throw DataError(where + "the instruments do not determine " + label +
                    " (input not persistently exciting, or orders too high)");
  return qr.solve(rhs.cwiseQuotient(rs)).cwiseQuotient(cs);
}

}  // namespace microrov::sysid::detail
