#include "microrov/sysid/tfest.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "microrov/lti/discretize.hpp"
#include "microrov/sysid/arx.hpp"
#include "microrov/sysid/iv4.hpp"
#include "pem.hpp"
#include "regression.hpp"

namespace microrov::sysid {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// 1/D(s) in controllable canonical form, states [w^(N-1), ..., w', w] with w = input / D(s),
// discretised exactly: x[k+1] = phi x[k] + g1 v[k] (+ g2 (v[k+1] - v[k]) for a first-order hold).
struct Ccf {
  Poly den;  // monic, degree N
  MatrixXd phi;
  VectorXd g1, g2;
  bool foh = false;
  Index order() const { return phi.rows(); }
};

MatrixXd companion(const Poly& den) {
  const auto n = static_cast<Index>(den.size()) - 1;
  MatrixXd a = MatrixXd::Zero(n, n);
  for (Index j = 0; j < n; ++j) a(0, j) = -den[static_cast<std::size_t>(j) + 1];
  for (Index i = 1; i < n; ++i) a(i, i - 1) = 1.0;
  return a;
}

Ccf make_ccf(const Poly& den, double ts, bool foh) {
  Ccf f;
  f.den = den;
  f.foh = foh;
  const MatrixXd a = companion(den);
  const Index n = a.rows();
  if (!foh) {
    MatrixXd gamma;
    lti::expm_integral(a, ts, f.phi, gamma);
    f.g1 = gamma.col(0);
    f.g2 = VectorXd::Zero(n);
    return f;
  }
  MatrixXd big = MatrixXd::Zero(n + 2, n + 2);
  big.topLeftCorner(n, n) = a * ts;
  big(0, n) = ts;
  big(n, n + 1) = 1.0;
  const MatrixXd e = big.exp();
  f.phi = e.topLeftCorner(n, n);
  f.g1 = e.block(0, n, n, 1);
  f.g2 = e.block(0, n + 1, n, 1);
  return f;
}

// States at the samples, one column per sample, from rest.
MatrixXd states(const Ccf& f, const std::vector<double>& v) {
  const Index n = f.order();
  const auto ns = static_cast<Index>(v.size());
  MatrixXd z(n, ns);
  VectorXd x = VectorXd::Zero(n), next(n);
  for (Index k = 0; k < ns; ++k) {
    z.col(k) = x;
    if (k + 1 == ns) break;
    const auto kk = static_cast<std::size_t>(k);
    next.noalias() = f.phi * x;
    next += f.g1 * v[kk];
    if (f.foh) next += f.g2 * (v[kk + 1] - v[kk]);
    x = next;
  }
  return z;
}

// Response to a Dirac impulse at t = 0 (x(0+) = e1), at the samples.
MatrixXd impulse_states(const Ccf& f, std::size_t samples) {
  const Index n = f.order();
  MatrixXd z(n, static_cast<Index>(samples));
  VectorXd x = VectorXd::Zero(n), next(n);
  x(0) = 1.0;
  for (Index k = 0; k < z.cols(); ++k) {
    z.col(k) = x;
    next.noalias() = f.phi * x;
    x = next;
  }
  return z;
}

// num(s) / D(s) applied to the signal whose states are z (v is that signal, for a direct term).
VectorXd output(const Ccf& f, const MatrixXd& z, const std::vector<double>* v, Poly num) {
  const Index n = f.order();
  while (num.size() > 1 && num.front() == 0.0 && static_cast<Index>(num.size()) > n) num.erase(num.begin());
  if (static_cast<Index>(num.size()) > n + 1) throw std::logic_error("tfest: improper filter");
  double d = 0.0;
  if (static_cast<Index>(num.size()) == n + 1) {
    d = num[0];
    for (std::size_t k = 0; k < num.size(); ++k) num[k] -= d * f.den[k];
    num.erase(num.begin());
  }
  VectorXd c = VectorXd::Zero(n);
  for (std::size_t k = 0; k < num.size(); ++k) c(n - static_cast<Index>(num.size()) + static_cast<Index>(k)) = num[k];
  VectorXd y = z.transpose() * c;
  if (d != 0.0 && v != nullptr)
    for (Index k = 0; k < y.size(); ++k) y(k) += d * (*v)[static_cast<std::size_t>(k)];
  return y;
}

Poly s_power(int k) {
  Poly p(static_cast<std::size_t>(k) + 1, 0.0);
  p[0] = 1.0;
  return p;
}

bool is_hurwitz(const Poly& a) {
  if (a.size() <= 1) return true;
  for (const lti::Complex& r : lti::roots(a))
    if (!(r.real() < 0.0)) return false;
  return true;
}

// Right half-plane roots reflected (s -> -conj(s)); roots on the axis moved just left of it.
Poly hurwitz_stab(const Poly& a) {
  if (is_hurwitz(a)) return a;
  lti::Roots r = lti::roots(a);
  double scale = 0.0;
  for (const lti::Complex& s : r) scale = std::max(scale, std::abs(s));
  for (lti::Complex& s : r) {
    if (s.real() > 0.0) s = -std::conj(s);
    if (!(s.real() < 0.0)) s = lti::Complex(-1e-6 * std::max(scale, 1e-6), s.imag());
  }
  return lti::poly(r);
}

// Initial A(s) from the poles of a discrete model: s = ln(z) / Ts.
Poly initial_den(const IdData& data, int np) {
  PolyModel dm;
  try {
    dm = iv4(data, ArxOrders(np, np, 1));
  } catch (const DataError&) {
    dm = arx(data, ArxOrders(np, np, 1));
  }
  const Poly a = polystab(dm.a);
  lti::Roots zs = lti::roots(a);
  lti::Roots ss;
  for (lti::Complex z : zs) {
    if (std::abs(z) < 1e-6) z = 1e-6;  // a very fast pole: place it well beyond Nyquist
    lti::Complex s = std::log(z) / data.ts;
    if (z.imag() == 0.0) s = lti::Complex(std::log(std::abs(z)) / data.ts, 0.0);
    ss.push_back(s);
  }
  while (static_cast<int>(ss.size()) < np) ss.emplace_back(-1.0 / data.ts, 0.0);
  return hurwitz_stab(lti::poly(ss));
}

// Samples to skip while the prefilter's initial transient decays: three time constants of its
// slowest pole, at most a quarter of the record.
std::size_t transient_samples(const Poly& den, double ts, std::size_t n) {
  double slow = std::numeric_limits<double>::infinity();
  for (const lti::Complex& r : lti::roots(den)) slow = std::min(slow, -r.real());
  if (!(slow > 0.0) || !std::isfinite(slow)) return n / 4;
  return std::min(n / 4, static_cast<std::size_t>(std::ceil(3.0 / slow / ts)));
}

struct TfParams {
  Poly num, den;
};

TfParams unpack(const VectorXd& th, int np, int nz) {
  TfParams p;
  for (int j = 0; j <= nz; ++j) p.num.push_back(th(j));
  p.den.push_back(1.0);
  for (int i = 1; i <= np; ++i) p.den.push_back(th(nz + i));
  return p;
}

// One SRIVC pass with prefilter 1/A_j: instruments from the model B_j/A_j, or without b_j the
// plain state-variable-filter least squares.
VectorXd srivc_step(const IdData& data, int np, int nz, const Poly& a_j, const Poly* b_j) {
  const std::vector<double>& u = data.u[0];
  const std::vector<double>& y = data.y;
  const auto ns = static_cast<Index>(data.size());
  const Ccf fu = make_ccf(a_j, data.ts, false);
  const Ccf fy = make_ccf(a_j, data.ts, true);
  const MatrixXd zu = states(fu, u);
  const MatrixXd zy = states(fy, y);
  // Derivative i of the filtered signal is state np-1-i; derivative np follows from the filter.
  auto derivative = [&](const MatrixXd& z, const std::vector<double>& v, int i) -> VectorXd {
    if (i < np) return z.row(np - 1 - i).transpose();
    VectorXd dn = Eigen::Map<const VectorXd>(v.data(), ns);
    for (int k = 1; k <= np; ++k) dn -= a_j[static_cast<std::size_t>(k)] * z.row(k - 1).transpose();
    return dn;
  };
  const Index d = np + nz + 1;
  MatrixXd phi(ns, d), zeta(ns, d);
  for (int i = 1; i <= np; ++i) phi.col(i - 1) = -derivative(zy, y, np - i);
  for (int j = 0; j <= nz; ++j) phi.col(np + j) = derivative(zu, u, nz - j);
  const VectorXd target = derivative(zy, y, np);
  if (b_j != nullptr) {
    // Filtered instrument s^i B_j / A_j^2 u, exact for the held input.
    const Ccf f2 = make_ccf(conv(a_j, a_j), data.ts, false);
    const MatrixXd z2 = states(f2, u);
    zeta = phi;
    for (int i = 1; i <= np; ++i) zeta.col(i - 1) = -output(f2, z2, &u, conv(s_power(np - i), *b_j));
  }
  const std::size_t k0 = transient_samples(a_j, data.ts, data.size());
  const Index rows = ns - static_cast<Index>(k0);
  const MatrixXd phi_r = phi.bottomRows(rows);
  const VectorXd t_r = target.tail(rows);
  VectorXd ab;
  if (b_j == nullptr) {
    VectorXd scale = phi_r.colwise().norm().transpose();
    for (Index j = 0; j < d; ++j)
      if (!(scale(j) > 0.0)) scale(j) = 1.0;
    const MatrixXd ps = phi_r * scale.cwiseInverse().asDiagonal();
    ab = ps.colPivHouseholderQr().solve(t_r).cwiseQuotient(scale);
  } else {
    ab = detail::iv_solve(zeta.bottomRows(rows), phi_r, t_r, data.where(), "tfest");
  }
  // Regression order [a, b] to the parameter order [b, a].
  VectorXd th(d);
  th.head(nz + 1) = ab.tail(nz + 1);
  th.tail(np) = ab.head(np);
  return th;
}

// theta = [b0..b_nz, a1..a_np, p0..p_{np-1}], the free response P(s)/A(s) when estimated.
class TfOeProblem : public detail::PemProblem {
 public:
  TfOeProblem(const IdData& d, int np, int nz, bool ic) : d_(d), np_(np), nz_(nz), ic_(ic) {
    y_ = Eigen::Map<const VectorXd>(d.y.data(), static_cast<Index>(d.size()));
  }

  bool prepare(const VectorXd& th) {
    p_ = unpack(th, np_, nz_);
    if (!th.allFinite() || !is_hurwitz(p_.den)) return false;
    ic_num_.clear();
    if (ic_)
      for (int j = 0; j < np_; ++j) ic_num_.push_back(th(np_ + nz_ + 1 + j));
    f_ = make_ccf(conv(p_.den, p_.den), d_.ts, false);
    if (!f_.phi.allFinite()) return false;
    zu_ = states(f_, d_.u[0]);
    if (ic_) zi_ = impulse_states(f_, d_.size());
    return true;
  }

  VectorXd response() const {
    VectorXd yhat = output(f_, zu_, &d_.u[0], conv(p_.num, p_.den));
    if (ic_) yhat += output(f_, zi_, nullptr, conv(ic_num_, p_.den));
    return yhat;
  }

  bool errors(const VectorXd& th, VectorXd& eps) override {
    if (!prepare(th)) return false;
    eps = y_ - response();
    return eps.allFinite();
  }

  void gradient(const VectorXd& th, const VectorXd& eps, MatrixXd& psi) override {
    (void)eps;
    prepare(th);
    const auto ns = static_cast<Index>(d_.size());
    psi.resize(ns, th.size());
    for (int j = 0; j <= nz_; ++j) psi.col(j) = output(f_, zu_, &d_.u[0], conv(s_power(nz_ - j), p_.den));
    for (int i = 1; i <= np_; ++i) {
      VectorXd g = output(f_, zu_, &d_.u[0], conv(s_power(np_ - i), p_.num));
      if (ic_) g += output(f_, zi_, nullptr, conv(s_power(np_ - i), ic_num_));
      psi.col(nz_ + i) = -g;
    }
    if (ic_)
      for (int j = 0; j < np_; ++j) psi.col(np_ + nz_ + 1 + j) = output(f_, zi_, nullptr, conv(s_power(np_ - 1 - j), p_.den));
  }

 private:
  const IdData& d_;
  int np_, nz_;
  bool ic_;
  VectorXd y_;
  TfParams p_;
  Poly ic_num_;
  Ccf f_;
  MatrixXd zu_, zi_;
};

}  // namespace

IdTf tfest(const IdData& data, int np, int nz, const TfestOptions& opt) {
  if (np < 1 || np > 20) throw std::invalid_argument("tfest: the number of poles must be 1 .. 20");
  if (nz < 0 || nz > np) throw std::invalid_argument("tfest: the number of zeros must be 0 .. np");
  if (opt.srivc_iterations < 0) throw std::invalid_argument("tfest: srivc_iterations must be >= 0");
  if (data.inputs() != 1) throw DataError(data.where() + "tfest: one input only (the data have " + std::to_string(data.inputs()) + ")");
  const bool ic = opt.initial_condition == InitialCondition::estimate;
  const std::size_t d = static_cast<std::size_t>(np + nz + 1);
  const std::size_t nic = ic ? static_cast<std::size_t>(np) : 0;
  const std::string label = "tfest (" + std::to_string(np) + " poles, " + std::to_string(nz) + " zeros)";
  detail::check_data(data, 1, 0, std::max(d + nic, static_cast<std::size_t>(3 * np + 2)), label);

  // SRIVC initialisation.
  Poly a_j = initial_den(data, np);
  VectorXd th = srivc_step(data, np, nz, a_j, nullptr);
  int srivc_done = 0;
  for (int it = 0; it < opt.srivc_iterations; ++it) {
    TfParams p = unpack(th, np, nz);
    const Poly a_stab = hurwitz_stab(p.den);
    VectorXd next;
    try {
      next = srivc_step(data, np, nz, a_stab, &p.num);
    } catch (const DataError&) {
      break;  // instruments degenerate: keep the last estimate
    }
    if (!next.allFinite()) break;
    ++srivc_done;
    const double change = (next - th).norm() / std::max(th.norm(), 1e-300);
    th = next;
    if (change < opt.srivc_tolerance) break;
  }
  {
    TfParams p = unpack(th, np, nz);
    const Poly a_stab = hurwitz_stab(p.den);
    for (int i = 1; i <= np; ++i) th(nz + i) = a_stab[static_cast<std::size_t>(i)];
  }

  TfOeProblem problem(data, np, nz, ic);
  VectorXd theta = VectorXd::Zero(static_cast<Index>(d + nic));
  theta.head(static_cast<Index>(d)) = th;
  if (ic) {
    VectorXd eps;
    MatrixXd psi;
    if (problem.errors(theta, eps)) {
      problem.gradient(theta, eps, psi);
      const MatrixXd basis = psi.rightCols(static_cast<Index>(nic));
      theta.tail(static_cast<Index>(nic)) = basis.colPivHouseholderQr().solve(eps);
      if (!theta.allFinite()) theta.tail(static_cast<Index>(nic)).setZero();
    }
  }
  detail::PemResult r = detail::minimise(problem, theta, opt.search);

  IdTf m;
  const TfParams p = unpack(r.theta, np, nz);
  m.num = p.num;
  m.den = p.den;
  m.data_ts = data.ts;
  m.input_name = data.input_names[0];
  m.output_name = data.output_name;
  detail::set_pem_results(m, r, Eigen::Map<const VectorXd>(data.y.data(), static_cast<Index>(data.size())), d, nic,
                          "tfest: SRIVC start (" + std::to_string(srivc_done) +
                              " iterations), then output-error minimisation (Gauss-Newton / Levenberg-Marquardt)",
                          to_string(opt.initial_condition));
  return m;
}

}  // namespace microrov::sysid
