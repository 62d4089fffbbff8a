#include "microrov/sysid/arx.hpp"

#include <cmath>

#include "regression.hpp"

namespace microrov::sysid {

namespace detail {

// Ljung (1999), pp 318-319: "Solving for the LS estimate by QR factorization".
Eigen::VectorXd qr_least_squares(Eigen::MatrixXd& m, Eigen::MatrixXd& r11, double& rss, const std::vector<std::string>& names,
                                 const std::string& where, const std::string& label) {
  const Eigen::Index d = m.cols() - 1;
  const Eigen::VectorXd col_norm = m.colwise().norm().transpose();
  Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(m);
  const Eigen::MatrixXd r = m.topRows(d + 1).triangularView<Eigen::Upper>();
  for (Eigen::Index j = 0; j < d; ++j) {
    if (!(std::abs(r(j, j)) > 1e-10 * col_norm(j))) {
      throw DataError(where + "the data do not determine " + label + ": the regressor of " +
                      names[static_cast<std::size_t>(j)] +
                      " is a linear combination of the others (input not persistently exciting, or orders too high)");
    }
  }
  r11 = r.topLeftCorner(d, d);
  rss = r(d, d) * r(d, d);
  return r11.triangularView<Eigen::Upper>().solve(r.col(d).head(d));
}

}  // namespace detail

PolyModel arx(const IdData& data, const ArxOrders& o) {
  detail::check_orders(o.na, o.nb, 0, o.nk, "arx");
  PolyModel m = PolyModel::with_orders(Structure::arx, o.na, o.nb, 0, {}, o.nk, data.ts);
  m.input_names = data.input_names;
  m.output_name = data.output_name;
  const std::size_t n0 = detail::arx_start(o.na, o.nb, o.nk);
  const std::size_t d = m.parameter_count();
  detail::check_data(data, o.nb.size(), n0, d, m.label());

  const auto dd = static_cast<Eigen::Index>(d);
  Eigen::MatrixXd phi_y = detail::arx_regressors(data.y, data.u, o.na, o.nb, o.nk, n0, 1);
  phi_y.col(dd) = detail::tail(data.y, n0);
  const double y_spread = (phi_y.col(dd).array() - phi_y.col(dd).mean()).matrix().norm();
  const auto rows = phi_y.rows();
  Eigen::MatrixXd r11;
  double rss = 0.0;
  const Eigen::VectorXd theta = detail::qr_least_squares(phi_y, r11, rss, m.parameter_names(), data.where(), m.label());
  m.set_parameters(theta);

  const auto n = static_cast<double>(rows);
  m.noise_variance = rss / (n - static_cast<double>(d));
  const Eigen::MatrixXd r_inv = r11.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(r11.rows(), r11.cols()));
  m.covariance = m.noise_variance * (r_inv * r_inv.transpose());

  m.report.method = "arx: least squares by QR factorisation";
  m.report.initial_condition = "truncate";
  m.report.samples = static_cast<std::size_t>(rows);
  m.report.parameters = d;
  m.report.criteria = criteria(rss / n, m.report.samples, d);
  m.report.initial_loss = m.report.criteria.loss;
  m.report.fit_pct = y_spread > 0.0 ? 100.0 * (1.0 - std::sqrt(rss) / y_spread) : 0.0;
  return m;
}

}  // namespace microrov::sysid
