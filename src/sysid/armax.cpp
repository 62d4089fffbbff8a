#include "microrov/sysid/armax.hpp"

#include <algorithm>
#include <cmath>

#include "ar.hpp"
#include "microrov/sysid/arx.hpp"
#include "pem.hpp"
#include "regression.hpp"

namespace microrov::sysid {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// In place: x <- x / C(q), zero initial state (C monic).
void ar_filter_inplace(const Poly& c, double* x, Eigen::Index n, Eigen::Index stride) {
  const auto nc = static_cast<Eigen::Index>(c.size()) - 1;
  for (Eigen::Index t = 0; t < n; ++t) {
    double acc = x[t * stride];
    for (Eigen::Index k = 1; k <= nc && k <= t; ++k) acc -= c[static_cast<std::size_t>(k)] * x[(t - k) * stride];
    x[t * stride] = acc;
  }
}

class ArmaxProblem : public detail::PemProblem {
 public:
  ArmaxProblem(const MatrixXd& phi_ab, const VectorXd& y, int nc) : phi_(phi_ab), y_(y), nc_(nc) {}

  Poly c_of(const VectorXd& th) const {
    Poly c{1.0};
    for (int k = 0; k < nc_; ++k) c.push_back(th(phi_.cols() + k));
    return c;
  }

  bool errors(const VectorXd& th, VectorXd& eps) override {
    const Poly c = c_of(th);
    if (!is_stable_z_inverse(c)) return false;
    eps.noalias() = y_ - phi_ * th.head(phi_.cols());
    ar_filter_inplace(c, eps.data(), eps.size(), 1);
    return eps.allFinite();
  }

  void gradient(const VectorXd& th, const VectorXd& eps, MatrixXd& psi) override {
    const Eigen::Index n = phi_.rows(), dab = phi_.cols();
    psi.resize(n, dab + nc_);
    psi.leftCols(dab) = phi_;
    for (int k = 1; k <= nc_; ++k) {
      const Eigen::Index col = dab + k - 1;
      for (Eigen::Index t = 0; t < n; ++t) psi(t, col) = t >= k ? eps(t - k) : 0.0;
    }
    const Poly c = c_of(th);
    for (Eigen::Index j = 0; j < psi.cols(); ++j) ar_filter_inplace(c, psi.col(j).data(), n, 1);
  }

  void constrain(VectorXd& th) override {
    if (nc_ == 0) return;
    const Poly c = c_of(th);
    if (!th.tail(nc_).allFinite() || is_stable_z_inverse(c)) return;
    const Poly s = polystab(c);
    for (int k = 0; k < nc_; ++k) th(phi_.cols() + k) = s[static_cast<std::size_t>(k) + 1];
  }

 private:
  const MatrixXd& phi_;
  const VectorXd& y_;
  int nc_;
};

}  // namespace

PolyModel armax_initial(const IdData& data, const ArmaxOrders& o) {
  detail::check_orders(o.na, o.nb, o.nc, o.nk, "armax");
  PolyModel m = PolyModel::with_orders(Structure::armax, o.na, o.nb, o.nc, {}, o.nk, data.ts);
  m.input_names = data.input_names;
  m.output_name = data.output_name;
  const std::size_t n0 = detail::arx_start(o.na, o.nb, o.nk);
  detail::check_data(data, o.nb.size(), n0, m.parameter_count(), m.label());

  // Stages 1 and 2.
  const PolyModel ls = arx(data, ArxOrders(o.na, o.nb, o.nk));
  Eigen::VectorXd ab = ls.parameters();
  if (o.na > 0) {
    try {
      ab = detail::iv_arx(data, o.na, o.nb, o.nk, n0, ls.a, ls.b, m.label());
    } catch (const DataError&) {
      // Instruments too weak (e.g. a nearly constant input): keep least squares.
    }
  }
  const Eigen::Index dab = ab.size();
  Eigen::VectorXd th = Eigen::VectorXd::Zero(dab + o.nc);
  th.head(dab) = ab;

  // Stages 3 and 4.
  if (o.nc > 0) {
    const Eigen::MatrixXd phi = detail::arx_regressors(data.y, data.u, o.na, o.nb, o.nk, n0);
    const Eigen::VectorXd v = detail::tail(data.y, n0) - phi * ab;
    const auto nv = static_cast<std::size_t>(v.size());
    int sum_nb = 0;
    for (int x : o.nb) sum_nb += x;
    const int order = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(o.na + sum_nb + 4 * o.nc), nv / 3));
    const Poly l = detail::ar_yule_walker(v.data(), nv, order);
    const std::vector<double> vv(v.data(), v.data() + v.size());
    const std::vector<double> e = filter(l, {1.0}, vv);
    const auto start = static_cast<std::size_t>(order + o.nc);
    if (nv > start + static_cast<std::size_t>(o.nc) + 2) {
      const auto rows = static_cast<Eigen::Index>(nv - start);
      Eigen::MatrixXd pe(rows, o.nc);
      Eigen::VectorXd target(rows);
      for (Eigen::Index r = 0; r < rows; ++r) {
        const std::size_t t = start + static_cast<std::size_t>(r);
        target(r) = vv[t] - e[t];
        for (int k = 1; k <= o.nc; ++k) pe(r, k - 1) = e[t - static_cast<std::size_t>(k)];
      }
      const Eigen::VectorXd c = pe.colPivHouseholderQr().solve(target);
      Poly cp{1.0};
      for (int k = 0; k < o.nc; ++k) cp.push_back(std::isfinite(c(k)) ? c(k) : 0.0);
      cp = polystab(cp);
      for (int k = 0; k < o.nc; ++k) th(dab + k) = cp[static_cast<std::size_t>(k) + 1];
    }
  }
  m.set_parameters(th);
  m.report.method = "armax: four-stage LS-IV start";
  m.report.initial_condition = "zero";
  return m;
}

PolyModel armax(const IdData& data, const ArmaxOrders& o, const SearchOptions& search) {
  PolyModel m = armax_initial(data, o);
  const std::size_t n0 = detail::arx_start(o.na, o.nb, o.nk);
  const Eigen::MatrixXd phi = detail::arx_regressors(data.y, data.u, o.na, o.nb, o.nk, n0);
  const Eigen::VectorXd y = detail::tail(data.y, n0);
  ArmaxProblem problem(phi, y, o.nc);
  detail::PemResult r = detail::minimise(problem, m.parameters(), search);
  m.set_parameters(r.theta);
  double lambda = 0.0;
  m.covariance = detail::pem_covariance(r.psi, r.eps, lambda);
  m.noise_variance = lambda;

  const std::size_t d = m.parameter_count();
  m.report.method = "armax: LS-IV start, then prediction-error minimisation (Gauss-Newton / Levenberg-Marquardt)";
  m.report.initial_condition = "zero";
  m.report.termination = r.termination;
  m.report.iterations = r.iterations;
  m.report.history = r.history;
  m.report.initial_loss = r.initial_loss;
  m.report.samples = static_cast<std::size_t>(y.size());
  m.report.parameters = d;
  m.report.criteria = criteria(r.eps.squaredNorm() / static_cast<double>(y.size()), m.report.samples, d);
  m.report.fit_pct = detail::prediction_fit(y, r.eps);
  return m;
}

}  // namespace microrov::sysid
