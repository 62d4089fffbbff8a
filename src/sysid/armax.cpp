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

// theta = [a, b, c, x]: x are nic pulses added to the equation error at the first samples of
// the window, C eps = v + sum_j x_j delta(t - j). They span every initial state of the 1/C
// recursion, enter linearly, and leave d eps / d c_k = -eps(t-k)/C exact.
class ArmaxProblem : public detail::PemProblem {
 public:
  ArmaxProblem(const MatrixXd& phi_ab, const VectorXd& y, int nc, int nic) : phi_(phi_ab), y_(y), nc_(nc), nic_(nic) {}

  Poly c_of(const VectorXd& th) const {
    Poly c{1.0};
    for (int k = 0; k < nc_; ++k) c.push_back(th(phi_.cols() + k));
    return c;
  }

  bool errors(const VectorXd& th, VectorXd& eps) override {
    const Poly c = c_of(th);
    if (!th.allFinite() || !is_stable_z_inverse(c)) return false;
    eps.noalias() = y_ - phi_ * th.head(phi_.cols());
    for (int j = 0; j < nic_ && j < eps.size(); ++j) eps(j) += th(phi_.cols() + nc_ + j);
    detail::ar_filter_inplace(c, eps.data(), eps.size());
    return eps.allFinite();
  }

  void gradient(const VectorXd& th, const VectorXd& eps, MatrixXd& psi) override {
    const Eigen::Index n = phi_.rows(), dab = phi_.cols();
    const Poly c = c_of(th);
    psi.resize(n, dab + nc_ + nic_);
    // Regressor columns through 1/C, all columns advanced together so that their recursions
    // overlap in the pipeline (each alone is latency bound).
    for (Eigen::Index t = 0; t < n; ++t) {
      const Eigen::Index kmax = std::min<Eigen::Index>(nc_, t);
      for (Eigen::Index j = 0; j < dab; ++j) {
        double acc = phi_(t, j);
        for (Eigen::Index k = 1; k <= kmax; ++k) acc -= c[static_cast<std::size_t>(k)] * psi(t - k, j);
        psi(t, j) = acc;
      }
    }
    // eps is zero before the window and the pulses start from rest, so these columns are shifts
    // of one filtered signal each: eps/C and the impulse response of 1/C.
    if (nc_ > 0) {
      VectorXd ef = eps;
      detail::ar_filter_inplace(c, ef.data(), n);
      for (int k = 1; k <= nc_; ++k) {
        auto col = psi.col(dab + k - 1);
        col.head(std::min<Eigen::Index>(k, n)).setZero();
        if (n > k) col.tail(n - k) = ef.head(n - k);
      }
    }
    if (nic_ > 0) {
      VectorXd h = VectorXd::Zero(n);
      h(0) = 1.0;
      detail::ar_filter_inplace(c, h.data(), n);
      for (int j = 0; j < nic_; ++j) {
        auto col = psi.col(dab + nc_ + j);
        col.head(std::min<Eigen::Index>(j, n)).setZero();
        if (n > j) col.tail(n - j) = -h.head(n - j);
      }
    }
  }

  void constrain(VectorXd& th) override {
    if (nc_ == 0) return;
    const Poly c = c_of(th);
    if (!th.segment(phi_.cols(), nc_).allFinite() || is_stable_z_inverse(c)) return;
    const Poly s = polystab(c);
    for (int k = 0; k < nc_; ++k) th(phi_.cols() + k) = s[static_cast<std::size_t>(k) + 1];
  }

 private:
  const MatrixXd& phi_;
  const VectorXd& y_;
  int nc_, nic_;
};

}  // namespace

namespace {

// The four-stage start on prebuilt regressors phi (rows n0 ..) and output rows y.
Eigen::VectorXd armax_start(const IdData& data, const ArmaxOrders& o, std::size_t n0, const Eigen::MatrixXd& phi,
                            const Eigen::VectorXd& y, const std::string& label) {
  // Stage 1: least squares (normal equations suffice for a start), A stabilised for stage 2.
  Eigen::VectorXd ab = detail::ls_normal(phi, y, data.where(), label);
  if (o.na > 0) {
    PolyModel ls = PolyModel::with_orders(Structure::arx, o.na, o.nb, 0, {}, o.nk, data.ts);
    ls.set_parameters(ab);
    try {
      ab = detail::iv_arx(data, phi, y, o.na, n0, ls.a, ls.b, label);  // stage 2
    } catch (const DataError&) {
      // Instruments too weak (e.g. a nearly constant input): keep least squares.
    }
  }
  const Eigen::Index dab = ab.size();
  Eigen::VectorXd th = Eigen::VectorXd::Zero(dab + o.nc);
  th.head(dab) = ab;
  if (o.nc == 0) return th;

  // Stage 3: long AR model of the equation error; its residuals estimate the innovations.
  const Eigen::VectorXd v = y - phi * ab;
  const auto nv = static_cast<std::size_t>(v.size());
  int sum_nb = 0;
  for (int x : o.nb) sum_nb += x;
  const int order = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(o.na + sum_nb + 4 * o.nc), nv / 3));
  const Poly l = detail::ar_yule_walker(v.data(), nv, order);
  std::vector<double> e(nv);
  filter(l, {1.0}, v.data(), e.data(), nv);

  // Stage 4: v(t) - e(t) = sum_k c_k e(t-k) by least squares, C stabilised.
  const auto start = static_cast<std::size_t>(order + o.nc);
  if (nv <= start + static_cast<std::size_t>(o.nc) + 2) return th;
  const auto rows = static_cast<Eigen::Index>(nv - start);
  Eigen::MatrixXd pe(rows, o.nc);
  Eigen::VectorXd target(rows);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::size_t t = start + static_cast<std::size_t>(r);
    target(r) = v(static_cast<Eigen::Index>(t)) - e[t];
    for (int k = 1; k <= o.nc; ++k) pe(r, k - 1) = e[t - static_cast<std::size_t>(k)];
  }
  const Eigen::VectorXd c = pe.colPivHouseholderQr().solve(target);
  Poly cp{1.0};
  for (int k = 0; k < o.nc; ++k) cp.push_back(std::isfinite(c(k)) ? c(k) : 0.0);
  cp = polystab(cp);
  for (int k = 0; k < o.nc; ++k) th(dab + k) = cp[static_cast<std::size_t>(k) + 1];
  return th;
}

PolyModel armax_model(const IdData& data, const ArmaxOrders& o, std::size_t extra_parameters) {
  detail::check_orders(o.na, o.nb, o.nc, o.nk, "armax");
  PolyModel m = PolyModel::with_orders(Structure::armax, o.na, o.nb, o.nc, {}, o.nk, data.ts);
  m.input_names = data.input_names;
  m.output_name = data.output_name;
  detail::check_data(data, o.nb.size(), detail::arx_start(o.na, o.nb, o.nk), m.parameter_count() + extra_parameters,
                     m.label());
  return m;
}

}  // namespace

PolyModel armax_initial(const IdData& data, const ArmaxOrders& o) {
  PolyModel m = armax_model(data, o, 0);
  const std::size_t n0 = detail::arx_start(o.na, o.nb, o.nk);
  const Eigen::MatrixXd phi = detail::arx_regressors(data.y, data.u, o.na, o.nb, o.nk, n0);
  m.set_parameters(armax_start(data, o, n0, phi, detail::tail(data.y, n0), m.label()));
  m.report.method = "armax: four-stage LS-IV start";
  m.report.initial_condition = "zero";
  return m;
}

PolyModel armax(const IdData& data, const ArmaxOrders& o, const PemOptions& opt) {
  const int nic = opt.initial_condition == InitialCondition::estimate ? o.nc : 0;
  PolyModel m = armax_model(data, o, static_cast<std::size_t>(nic));
  const std::size_t n0 = detail::arx_start(o.na, o.nb, o.nk);
  const Eigen::MatrixXd phi = detail::arx_regressors(data.y, data.u, o.na, o.nb, o.nk, n0);
  const Eigen::VectorXd y = detail::tail(data.y, n0);
  const std::size_t d = m.parameter_count();
  ArmaxProblem problem(phi, y, o.nc, nic);
  Eigen::VectorXd th = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d) + nic);
  th.head(static_cast<Eigen::Index>(d)) = armax_start(data, o, n0, phi, y, m.label());
  if (nic > 0) {
    // The initial conditions enter linearly: start them at their least-squares values, from the
    // errors of the start and the free responses of 1/C.
    Eigen::VectorXd eps;
    if (problem.errors(th, eps)) {
      const Poly c = problem.c_of(th);
      Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(eps.size(), nic);
      for (int j = 0; j < nic && j < eps.size(); ++j) {
        basis(j, j) = 1.0;
        detail::ar_filter_inplace(c, basis.col(j).data(), eps.size());
      }
      const Eigen::VectorXd x = basis.colPivHouseholderQr().solve(-eps);
      if (x.allFinite()) th.tail(nic) = x;
    }
  }
  detail::PemResult r = detail::minimise(problem, th, opt.search);
  m.set_parameters(r.theta.head(static_cast<Eigen::Index>(d)));
  detail::set_pem_results(m, r, y, d, static_cast<std::size_t>(nic),
                          "armax: LS-IV start, then prediction-error minimisation (Gauss-Newton / Levenberg-Marquardt)",
                          to_string(opt.initial_condition));
  return m;
}

}  // namespace microrov::sysid
