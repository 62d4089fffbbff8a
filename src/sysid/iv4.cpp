#include "microrov/sysid/iv4.hpp"

#include <cmath>

#include "ar.hpp"
#include "regression.hpp"

namespace microrov::sysid {

namespace detail {

std::vector<double> simulate_aux(const Poly& a, const std::vector<Poly>& b, const std::vector<std::vector<double>>& u) {
  std::vector<double> x(u.front().size(), 0.0);
  for (std::size_t i = 0; i < u.size(); ++i) {
    const std::vector<double> xi = filter(b[i], a, u[i]);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += xi[k];
  }
  return x;
}

Eigen::VectorXd iv_arx(const IdData& data, const Eigen::MatrixXd& phi, const Eigen::VectorXd& y, int na, std::size_t n0,
                       const Poly& aux_a, const std::vector<Poly>& aux_b, const std::string& label) {
  const std::vector<double> x = simulate_aux(polystab(aux_a), aux_b, data.u);
  // The instruments are phi with x in place of y: only that block is built.
  const auto rows = phi.rows();
  Eigen::MatrixXd zy(rows, na);
  for (int k = 1; k <= na; ++k) {
    const double* src = x.data() + n0 - static_cast<std::size_t>(k);
    double* dst = zy.col(k - 1).data();
    for (Eigen::Index r = 0; r < rows; ++r) dst[r] = -src[r];
  }
  const Eigen::Index d = phi.cols(), nu = d - na;
  Eigen::MatrixXd m(d, d);
  Eigen::VectorXd rhs(d), zn(d);
  m.topRows(na) = zy.transpose() * phi;
  m.bottomRows(nu) = phi.rightCols(nu).transpose() * phi;
  rhs.head(na) = zy.transpose() * y;
  rhs.tail(nu) = phi.rightCols(nu).transpose() * y;
  const Eigen::VectorXd pn = phi.colwise().norm().transpose();
  zn.head(na) = zy.colwise().norm().transpose();
  zn.tail(nu) = pn.tail(nu);
  return iv_solve_system(m, rhs, zn, pn, data.where(), label);
}

void ar_filter_inplace(const Poly& c, double* x, Eigen::Index n) {
  const auto nc = static_cast<Eigen::Index>(c.size()) - 1;
  if (nc <= 0) return;
  const Eigen::Index head = std::min(nc, n);
  for (Eigen::Index t = 1; t < head; ++t)
    for (Eigen::Index k = 1; k <= t; ++k) x[t] -= c[static_cast<std::size_t>(k)] * x[t - k];
  if (nc == 1) {
    const double c1 = c[1];
    for (Eigen::Index t = head; t < n; ++t) x[t] -= c1 * x[t - 1];
  } else if (nc == 2) {
    const double c1 = c[1], c2 = c[2];
    for (Eigen::Index t = head; t < n; ++t) x[t] -= c1 * x[t - 1] + c2 * x[t - 2];
  } else {
    for (Eigen::Index t = head; t < n; ++t) {
      double acc = x[t];
      for (Eigen::Index k = 1; k <= nc; ++k) acc -= c[static_cast<std::size_t>(k)] * x[t - k];
      x[t] = acc;
    }
  }
}

}  // namespace detail

PolyModel iv4(const IdData& data, const ArxOrders& o) {
  const PolyModel ls = arx(data, o);  // checks orders and data
  PolyModel m = ls;
  const std::string label = "iv4 [" + ls.label().substr(5);
  const std::size_t n0 = detail::arx_start(o.na, o.nb, o.nk);
  const std::size_t d = m.parameter_count();

  // Stage 2.
  const Eigen::MatrixXd phi = detail::arx_regressors(data.y, data.u, o.na, o.nb, o.nk, n0);
  const Eigen::VectorXd y0 = detail::tail(data.y, n0);
  m.set_parameters(detail::iv_arx(data, phi, y0, o.na, n0, ls.a, ls.b, label));
  const Poly a2 = m.a;
  const std::vector<Poly> b2 = m.b;

  // Stage 3: AR model of the equation error w = A2 y - B2 u.
  const Eigen::VectorXd w = y0 - phi * m.parameters();
  int nl = o.na;
  for (int v : o.nb) nl += v;
  nl = std::min<int>(nl, static_cast<int>(w.size() / 4));
  const Poly l = detail::ar_least_squares(std::vector<double>(w.data(), w.data() + w.size()), nl);

  // Stage 4: everything through L, instruments from the stage-2 model.
  IdData f = data;
  f.y = filter(l, {1.0}, data.y);
  for (std::size_t i = 0; i < f.inputs(); ++i) f.u[i] = filter(l, {1.0}, data.u[i]);
  const std::vector<double> x = filter(l, {1.0}, detail::simulate_aux(polystab(a2), b2, data.u));
  const std::size_t n1 = std::min(n0 + static_cast<std::size_t>(nl), data.size() - d - 2);
  const Eigen::MatrixXd phi_f = detail::arx_regressors(f.y, f.u, o.na, o.nb, o.nk, n1);
  const Eigen::MatrixXd z_f = detail::arx_regressors(x, f.u, o.na, o.nb, o.nk, n1);
  const Eigen::VectorXd yf = detail::tail(f.y, n1);
  const Eigen::VectorXd theta = detail::iv_solve(z_f, phi_f, yf, data.where(), label);
  m.set_parameters(theta);

  const Eigen::VectorXd eps_f = yf - phi_f * theta;
  const double lambda_f = eps_f.squaredNorm() / static_cast<double>(eps_f.size() - static_cast<Eigen::Index>(d));
  const Eigen::MatrixXd zp = z_f.transpose() * phi_f;
  const Eigen::MatrixXd zp_inv = zp.colPivHouseholderQr().inverse();
  m.covariance = lambda_f * zp_inv * (z_f.transpose() * z_f) * zp_inv.transpose();

  const Eigen::VectorXd eps = y0 - phi * theta;
  m.noise_variance = eps.squaredNorm() / static_cast<double>(eps.size() - static_cast<Eigen::Index>(d));
  m.report = EstimationReport{};
  m.report.method = "iv4: four-stage instrumental variables (Ljung 1999, 15.3)";
  m.report.initial_condition = "truncate";
  m.report.samples = static_cast<std::size_t>(eps.size());
  m.report.parameters = d;
  m.report.criteria = criteria(eps.squaredNorm() / static_cast<double>(eps.size()), m.report.samples, d);
  m.report.initial_loss = m.report.criteria.loss;
  m.report.fit_pct = detail::prediction_fit(y0, eps);
  return m;
}

}  // namespace microrov::sysid
