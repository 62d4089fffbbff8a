#include "microrov/lti/hinf_norm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "peak_search.hpp"
#include "response_evaluator.hpp"

namespace microrov::lti {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

double sigma_max_of(const Eigen::MatrixXcd& g) {
  if (g.size() == 0) return 0.0;
  if (g.size() == 1) return std::abs(g(0, 0));
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(g).singularValues()(0);
}

// Poles on the imaginary axis, to round-off: the peak gain is infinite.
bool has_axis_pole(const Eigen::VectorXcd& poles, double scale) {
  for (const Complex& p : poles)
    if (std::abs(p.real()) <= 1e-12 * std::max(std::abs(p), scale)) return true;
  return false;
}

// The continuous-time iteration: value and frequency of sup_w sigma_max(G(jw)); poles are A's.
PeakGain peak_gain_continuous(const StateSpace& sys, double tol, const Eigen::VectorXcd& poles) {
  const Eigen::Index n = sys.order();
  detail::ResponseEvaluator g_at(sys);
  const double a_scale = n > 0 ? 1e-3 * (1.0 + sys.a.lpNorm<Eigen::Infinity>()) : 1.0;
  if (has_axis_pole(poles, a_scale)) return {inf, 0.0};

  // Seed: DC, infinite frequency, the poles' natural frequencies and a coarse grid spanning them.
  PeakGain best{sigma_max_of(sys.d), inf};
  auto consider = [&](double w) {
    const double v = sigma_max_of(g_at.at(Complex(0.0, w)));
    if (v > best.value) best = {v, w};
    return v;
  };
  consider(0.0);
  double w_lo = inf, w_hi = 0.0;
  for (const Complex& p : poles) {
    const double wn = std::abs(p);
    consider(wn);
    if (p.imag() != 0.0) consider(std::abs(p.imag()));
    if (wn > 0.0) w_lo = std::min(w_lo, wn), w_hi = std::max(w_hi, wn);
  }
  double step = std::log(10.0) / 8.0;  // the grid's spacing in ln w
  if (w_hi > 0.0) {
    const double lo = std::log10(w_lo) - 1.0, hi = std::log10(w_hi) + 1.0;
    constexpr int k = 24;
    for (int i = 0; i <= k; ++i) consider(std::pow(10.0, lo + (hi - lo) * i / k));
    step = std::log(10.0) * (hi - lo) / k;
  }
  if (n == 0 || best.value == 0.0) return best;
  // Polish the best seed by parabolic steps in ln w: a smooth peak is found to round-off in a few
  // evaluations, and then a single Hamiltonian usually confirms it.
  if (best.frequency > 0.0 && std::isfinite(best.frequency)) {
    const double x1 = std::log(best.frequency);
    detail::refine_peak([&](double x) { return consider(std::exp(x)); }, x1 - step, x1, x1 + step, 12);
  }

  const Eigen::Index p = sys.inputs(), q = sys.outputs();
  const Eigen::MatrixXd& a = sys.a;
  const Eigen::MatrixXd& b = sys.b;
  const Eigen::MatrixXd& c = sys.c;
  const Eigen::MatrixXd& d = sys.d;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double g = (1.0 + 2.0 * tol) * best.value;
    // R = g^2 I - D'D and S = g^2 I - DD' are positive definite: g exceeds sigma_max(D).
    const Eigen::MatrixXd r = g * g * Eigen::MatrixXd::Identity(p, p) - d.transpose() * d;
    const Eigen::MatrixXd s = g * g * Eigen::MatrixXd::Identity(q, q) - d * d.transpose();
    const Eigen::LLT<Eigen::MatrixXd> r_llt(r), s_llt(s);
    const Eigen::MatrixXd a_h = a + b * r_llt.solve(d.transpose() * c);
    Eigen::MatrixXd h(2 * n, 2 * n);
    h.topLeftCorner(n, n) = a_h;
    h.topRightCorner(n, n) = g * b * r_llt.solve(b.transpose());
    h.bottomLeftCorner(n, n) = -g * c.transpose() * s_llt.solve(c);
    h.bottomRightCorner(n, n) = -a_h.transpose();
    Eigen::EigenSolver<Eigen::MatrixXd> es(h, false);
    if (es.info() != Eigen::Success) break;  // keep the bound found so far
    const double h_scale = 1e-3 * (1.0 + h.lpNorm<Eigen::Infinity>());
    std::vector<double> w;
    for (const Complex& e : es.eigenvalues())
      if (e.imag() >= 0.0 && std::abs(e.real()) <= 1e-8 * std::max(std::abs(e), h_scale)) w.push_back(e.imag());
    if (w.empty()) break;  // g is not reached anywhere: best is the peak to tol
    std::sort(w.begin(), w.end());
    // sigma_max crosses g at each w[i]; it exceeds g between some pair of them. The midpoints of
    // the intervals raise the level quadratically near the peak.
    const double before = best.value;
    consider(0.5 * w[0]);
    for (std::size_t i = 0; i + 1 < w.size(); ++i) consider(0.5 * (w[i] + w[i + 1]));
    for (double wi : w) consider(wi);
    if (!(best.value > before * (1.0 + tol))) break;  // no progress: the crossings were round-off
  }
  return best;
}

}  // namespace

StateSpace bilinear_to_continuous(const StateSpace& sys) {
  const Eigen::Index n = sys.order();
  if (n == 0) return StateSpace(sys.a, sys.b, sys.c, sys.d, 0.0);
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(sys.a + id);
  const Eigen::MatrixXd m = lu.inverse();
  if (!m.allFinite() || std::abs(lu.determinant()) < 1e-14) throw std::domain_error("bilinear map: the model has a pole at z = -1");
  const Eigen::MatrixXd mb = m * sys.b;
  return StateSpace(m * (sys.a - id), std::sqrt(2.0) * mb, std::sqrt(2.0) * sys.c * m, sys.d - sys.c * mb, 0.0);
}

namespace {
PeakGain peak_gain_with_poles(const StateSpace& sys, double tol, const Eigen::VectorXcd& poles) {
  if (!(tol > 0.0 && tol < 0.1)) throw std::invalid_argument("peak_gain: tol must be in (0, 0.1)");
  if (!sys.is_discrete()) return peak_gain_continuous(sys, tol, poles);
  for (const Complex& z : poles)
    if (std::abs(std::abs(z) - 1.0) <= 1e-12) return {inf, std::abs(std::arg(z)) / sys.ts};
  const StateSpace c = bilinear_to_continuous(sys);
  // The poles map as s = (z - 1) / (z + 1).
  Eigen::VectorXcd cp(poles.size());
  for (Eigen::Index i = 0; i < poles.size(); ++i) cp(i) = (poles(i) - 1.0) / (poles(i) + 1.0);
  const PeakGain g = peak_gain_continuous(c, tol, cp);
  // s = j tan(w Ts / 2): w = 2 atan(nu) / Ts, and nu = inf is the Nyquist frequency.
  return {g.value, 2.0 * std::atan(g.frequency) / sys.ts};
}
}  // namespace

PeakGain peak_gain(const StateSpace& sys, double tol) { return peak_gain_with_poles(sys, tol, poles(sys)); }

PeakGain hinfnorm(const StateSpace& sys, double tol) {
  const Eigen::VectorXcd ps = poles(sys);
  if (!is_stable(ps, sys.is_discrete())) return {inf, std::numeric_limits<double>::quiet_NaN()};
  return peak_gain_with_poles(sys, tol, ps);
}

Eigen::MatrixXcd freqresp(const StateSpace& sys, double w) {
  const Complex s = sys.is_discrete() ? std::exp(Complex(0.0, w * sys.ts)) : Complex(0.0, w);
  Eigen::MatrixXcd g = sys.d.cast<Complex>();
  if (sys.order() == 0) return g;
  Eigen::MatrixXcd m = -sys.a.cast<Complex>();
  m.diagonal().array() += s;
  return g + sys.c.cast<Complex>() * m.partialPivLu().solve(sys.b.cast<Complex>());
}

std::vector<Eigen::VectorXd> sigma(const StateSpace& sys, const std::vector<double>& w) {
  std::vector<Eigen::VectorXd> out;
  out.reserve(w.size());
  for (double wi : w) out.push_back(Eigen::JacobiSVD<Eigen::MatrixXcd>(freqresp(sys, wi)).singularValues());
  return out;
}

}  // namespace microrov::lti
