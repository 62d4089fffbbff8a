#include "microrov/sysid/oe.hpp"

#include <algorithm>
#include <cmath>

#include "microrov/sysid/arx.hpp"
#include "microrov/sysid/iv4.hpp"
#include "pem.hpp"
#include "regression.hpp"

namespace microrov::sysid {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// theta = [b (nb), f (nf), initial-condition pulses (nic)].
class OeProblem : public detail::PemProblem {
 public:
  OeProblem(const IdData& d, const OeOrders& o, std::size_t nic) : u_(d.u[0]), o_(o), nic_(nic), n_(d.size()) {
    y_ = Eigen::Map<const VectorXd>(d.y.data(), static_cast<Eigen::Index>(n_));
  }

  void split(const VectorXd& th, Poly& b, Poly& f) const {
    b.assign(static_cast<std::size_t>(o_.nk + o_.nb), 0.0);
    for (int k = 0; k < o_.nb; ++k) b[static_cast<std::size_t>(o_.nk + k)] = th(k);
    f.assign(static_cast<std::size_t>(o_.nf) + 1, 0.0);
    f[0] = 1.0;
    for (int k = 1; k <= o_.nf; ++k) f[static_cast<std::size_t>(k)] = th(o_.nb + k - 1);
  }

  // yhat = (B u + sum_j x_j pulse_j) / F, from rest at t = 0.
  void simulate(const VectorXd& th, const Poly& b, const Poly& f, std::vector<double>& yhat) const {
    std::vector<double> s(n_, 0.0);
    for (std::size_t t = 0; t < n_; ++t) {
      double acc = 0.0;
      for (std::size_t k = 0; k < b.size() && k <= t; ++k) acc += b[k] * u_[t - k];
      s[t] = acc;
    }
    for (std::size_t j = 0; j < nic_ && j < n_; ++j) s[j] += th(o_.nb + o_.nf + static_cast<Eigen::Index>(j));
    yhat.resize(n_);
    filter({1.0}, f, s.data(), yhat.data(), n_);
  }

  bool errors(const VectorXd& th, VectorXd& eps) override {
    Poly b, f;
    split(th, b, f);
    if (!is_stable_z_inverse(f)) return false;
    simulate(th, b, f, yhat_);
    eps = y_ - Eigen::Map<const VectorXd>(yhat_.data(), static_cast<Eigen::Index>(n_));
    return eps.allFinite();
  }

  void gradient(const VectorXd& th, const VectorXd& eps, MatrixXd& psi) override {
    (void)eps;
    Poly b, f;
    split(th, b, f);
    simulate(th, b, f, yhat_);
    const std::vector<double> uf = filter({1.0}, f, u_);
    const std::vector<double> yf = filter({1.0}, f, yhat_);
    std::vector<double> pulse(n_, 0.0);
    pulse[0] = 1.0;
    const std::vector<double> h = filter({1.0}, f, pulse);
    const auto n = static_cast<Eigen::Index>(n_);
    psi.resize(n, o_.nb + o_.nf + static_cast<Eigen::Index>(nic_));
    // All signals start from rest at t = 0, so filtering commutes with the shifts.
    for (int k = 0; k < o_.nb; ++k) {
      const auto lag = static_cast<Eigen::Index>(o_.nk + k);
      for (Eigen::Index t = 0; t < n; ++t) psi(t, k) = t >= lag ? uf[static_cast<std::size_t>(t - lag)] : 0.0;
    }
    for (int k = 1; k <= o_.nf; ++k)
      for (Eigen::Index t = 0; t < n; ++t) psi(t, o_.nb + k - 1) = t >= k ? -yf[static_cast<std::size_t>(t - k)] : 0.0;
    for (std::size_t j = 0; j < nic_; ++j) {
      const Eigen::Index col = o_.nb + o_.nf + static_cast<Eigen::Index>(j);
      const auto lag = static_cast<Eigen::Index>(j);
      for (Eigen::Index t = 0; t < n; ++t) psi(t, col) = t >= lag ? h[static_cast<std::size_t>(t - lag)] : 0.0;
    }
  }

 private:
  const std::vector<double>& u_;
  OeOrders o_;
  std::size_t nic_, n_;
  VectorXd y_;
  std::vector<double> yhat_;
};

}  // namespace

PolyModel oe(const IdData& data, const OeOrders& o, const PemOptions& opt) {
  if (o.nf < 0) throw std::invalid_argument("oe: nf must be >= 0");
  detail::check_orders(o.nf, {o.nb}, 0, {o.nk}, "oe");
  PolyModel m = PolyModel::with_orders(Structure::oe, 0, {o.nb}, 0, {o.nf}, {o.nk}, data.ts);
  if (data.inputs() != 1) throw DataError(data.where() + "oe: one input only (the data have " + std::to_string(data.inputs()) + ")");
  m.input_names = data.input_names;
  m.output_name = data.output_name;
  const std::size_t nic = opt.initial_condition == InitialCondition::estimate
                              ? static_cast<std::size_t>(std::max(o.nf, o.nb + o.nk - 1))
                              : 0;
  const std::size_t d = m.parameter_count();
  detail::check_data(data, 1, 0, d + nic, m.label());

  // Start from an ARX-structure IV estimate with A as F.
  PolyModel start;
  try {
    start = iv4(data, ArxOrders(o.nf, o.nb, o.nk));
  } catch (const DataError&) {
    start = arx(data, ArxOrders(o.nf, o.nb, o.nk));
  }
  m.b = start.b;
  m.f = {polystab(start.a)};
  VectorXd th = VectorXd::Zero(static_cast<Eigen::Index>(d + nic));
  th.head(static_cast<Eigen::Index>(d)) = m.parameters();

  OeProblem problem(data, o, nic);
  if (nic > 0) {
    // The initial conditions enter linearly: start them at their least-squares values.
    VectorXd eps;
    MatrixXd psi;
    if (problem.errors(th, eps)) {
      problem.gradient(th, eps, psi);
      const MatrixXd basis = psi.rightCols(static_cast<Eigen::Index>(nic));
      th.tail(static_cast<Eigen::Index>(nic)) = basis.colPivHouseholderQr().solve(eps);
      if (!th.allFinite()) th.tail(static_cast<Eigen::Index>(nic)).setZero();
    }
  }
  detail::PemResult r = detail::minimise(problem, th, opt.search);
  m.set_parameters(r.theta.head(static_cast<Eigen::Index>(d)));
  detail::set_pem_results(m, r, Eigen::Map<const VectorXd>(data.y.data(), static_cast<Eigen::Index>(data.size())), d, nic,
                          "oe: iv4 start, then prediction-error minimisation (Gauss-Newton / Levenberg-Marquardt)",
                          to_string(opt.initial_condition));
  return m;
}

}  // namespace microrov::sysid
