#include "microrov/lti/time_response.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace microrov::lti {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
constexpr std::size_t max_samples = 100000;
}

std::vector<double> time_vector(double t_final, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("time step must be a positive number");
  if (!(t_final >= 0.0) || !std::isfinite(t_final)) throw std::invalid_argument("final time must be a non-negative number");
  const double steps = std::ceil(t_final / dt - 1e-9);
  if (steps + 1 > 1e8) throw std::invalid_argument("time grid would have more than 10^8 samples");
  const auto n = static_cast<std::size_t>(steps) + 1;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * dt;
  return t;
}

TimeGrid default_time_grid(const TransferFunction& sys) { return default_time_grid(sys, poles(sys)); }

TimeGrid default_time_grid(const TransferFunction& sys, const Roots& sys_poles) {
  const double ts = sys.ts();
  double slow_decay = std::numeric_limits<double>::infinity();  // slowest stable decay rate
  double growth = 0.0, fastest = 0.0, undamped = std::numeric_limits<double>::infinity();
  bool integrator = false;
  for (Complex p : sys_poles) {
    if (sys.is_discrete()) {
      if (std::abs(p) < 1e-12) continue;  // a pure delay: no dynamics of its own
      p = std::log(p) / ts;
    }
    const double mag = std::abs(p);
    const double sigma = -p.real();
    if (mag < 1e-9) {
      integrator = true;
      continue;
    }
    fastest = std::max(fastest, mag);
    if (sigma > 1e-9 * mag) slow_decay = std::min(slow_decay, sigma);
    else if (sigma < -1e-9 * mag) growth = std::max(growth, -sigma);
    else undamped = std::min(undamped, std::abs(p.imag()));
  }
  double t_final = 0.0;
  if (growth > 0.0) t_final = 5.0 / growth;  // about 150x growth
  else {
    if (std::isfinite(slow_decay)) t_final = std::max(t_final, 7.0 / slow_decay);
    if (std::isfinite(undamped)) t_final = std::max(t_final, 10.0 * 2.0 * M_PI / undamped);
    if (integrator) t_final = std::max(t_final, fastest > 0.0 ? 10.0 / fastest : 10.0);
  }
  if (t_final == 0.0) t_final = sys.is_discrete() ? 10.0 * ts : 1.0;  // a static gain
  if (sys.is_discrete()) {
    t_final = std::min(std::ceil(t_final / ts - 1e-9) * ts, ts * static_cast<double>(max_samples - 1));
    return {t_final, ts};
  }
  double dt = t_final / 200.0;
  if (fastest > 0.0) dt = std::min(dt, 0.25 / fastest);
  dt = std::max(dt, t_final / static_cast<double>(max_samples - 1));
  return {t_final, dt};
}

namespace {

TimeGrid resolve_grid(const TransferFunction& sys, const TimeOptions& opt) {
  TimeGrid g = default_time_grid(sys);
  if (opt.t_final > 0.0) g.t_final = opt.t_final;
  if (!sys.is_discrete() && opt.dt > 0.0) g.dt = opt.dt;
  if (!sys.is_discrete() && opt.t_final > 0.0 && opt.dt <= 0.0)
    g.dt = std::min(g.dt, opt.t_final / 200.0);
  if (!std::isfinite(g.t_final) || g.t_final < 0.0) throw std::invalid_argument("final time must be positive");
  return g;
}

// x[k+1] = phi x[k] + g1 u[k] + g2 (u[k+1] - u[k]),  y[k] = c x[k] + d u[k]
struct Stepper {
  MatrixXd phi, g1, g2, c;
  double d = 0.0;
};

Stepper make_stepper(const StateSpace& sys, double dt, Method hold) {
  if (sys.inputs() != 1 || sys.outputs() != 1) throw std::invalid_argument("lsim: model must be SISO");
  Stepper s;
  s.c = sys.c;
  s.d = sys.d(0, 0);
  const Eigen::Index n = sys.order();
  if (sys.is_discrete()) {
    s.phi = sys.a;
    s.g1 = sys.b;
    s.g2 = MatrixXd::Zero(n, 1);
    return s;
  }
  if (hold == Method::zoh) {
    MatrixXd gamma;
    expm_integral(sys.a, dt, s.phi, gamma);
    s.g1 = gamma * sys.b;
    s.g2 = MatrixXd::Zero(n, 1);
  } else if (hold == Method::foh) {
    MatrixXd big = MatrixXd::Zero(n + 2, n + 2);
    big.topLeftCorner(n, n) = sys.a * dt;
    big.block(0, n, n, 1) = sys.b * dt;
    big(n, n + 1) = 1.0;
    const MatrixXd e = big.exp();
    s.phi = e.topLeftCorner(n, n);
    s.g1 = e.block(0, n, n, 1);
    s.g2 = e.block(0, n + 1, n, 1);
  } else {
    throw std::invalid_argument("lsim: the input hold must be zoh or foh");
  }
  return s;
}

std::vector<double> run(const Stepper& s, const std::vector<double>& u, VectorXd x) {
  const std::size_t n = u.size();
  std::vector<double> y(n);
  VectorXd next(x.size());
  const VectorXd g1 = s.g1.col(0), g2 = s.g2.col(0);
  const Eigen::RowVectorXd c = s.c.row(0);
  for (std::size_t k = 0; k < n; ++k) {
    y[k] = c.dot(x) + s.d * u[k];
    if (k + 1 == n) break;
    next.noalias() = s.phi * x;
    next += g1 * u[k] + g2 * (u[k + 1] - u[k]);
    x.swap(next);
  }
  return y;
}

void check_uniform(const std::vector<double>& t, double expected_dt) {
  const double dt = t[1] - t[0];
  if (!(dt > 0.0)) throw std::invalid_argument("lsim: time must increase (sample 1)");
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double d = t[k] - t[k - 1];
    if (!std::isfinite(t[k]) || std::abs(d - dt) > 1e-6 * dt)
      throw std::invalid_argument("lsim: time must be uniformly spaced (sample " + std::to_string(k) + ")");
  }
  if (expected_dt > 0.0 && std::abs(dt - expected_dt) > 1e-6 * expected_dt)
    throw std::invalid_argument("lsim: time spacing differs from the model's sample time");
}

}  // namespace

TimeResponse lsim(const StateSpace& sys, const std::vector<double>& u, const std::vector<double>& t, Method hold,
                  const VectorXd& x0) {
  if (u.size() != t.size()) throw std::invalid_argument("lsim: input and time have different lengths");
  if (t.empty()) throw std::invalid_argument("lsim: no samples");
  for (std::size_t k = 0; k < u.size(); ++k)
    if (!std::isfinite(u[k])) throw std::invalid_argument("lsim: input sample " + std::to_string(k) + " is not finite");
  VectorXd x = x0.size() == 0 ? VectorXd::Zero(sys.order()) : x0;
  if (x.size() != sys.order()) throw std::invalid_argument("lsim: initial state has the wrong length");
  double dt = sys.is_discrete() ? sys.ts : 1.0;
  if (t.size() > 1) {
    check_uniform(t, sys.is_discrete() ? sys.ts : 0.0);
    dt = t[1] - t[0];
  }
  const Stepper s = make_stepper(sys, dt, hold);
  return {t, run(s, u, std::move(x))};
}

TimeResponse lsim(const TransferFunction& sys, const std::vector<double>& u, const std::vector<double>& t, Method hold) {
  if (!sys.is_proper()) throw std::invalid_argument("lsim: model is improper (more zeros than poles)");
  return lsim(tf2ss(sys), u, t, hold);
}

TimeResponse step(const TransferFunction& sys, const TimeOptions& opt) {
  if (!sys.is_proper()) throw std::invalid_argument("step: model is improper (more zeros than poles)");
  const TimeGrid g = resolve_grid(sys, opt);
  const std::vector<double> t = time_vector(g.t_final, g.dt);
  return lsim(tf2ss(sys), std::vector<double>(t.size(), 1.0), t);
}

TimeResponse impulse(const TransferFunction& sys, const TimeOptions& opt) {
  if (!sys.is_proper()) throw std::invalid_argument("impulse: model is improper (more zeros than poles)");
  const TimeGrid g = resolve_grid(sys, opt);
  const std::vector<double> t = time_vector(g.t_final, g.dt);
  const StateSpace ss = tf2ss(sys);
  std::vector<double> u(t.size(), 0.0);
  if (sys.is_discrete()) {
    u[0] = 1.0 / sys.ts();
    return lsim(ss, u, t);
  }
  // x(0+) = B after a Dirac impulse; the free response from there is y = C exp(A t) B.
  const Eigen::VectorXd x0 = ss.b.col(0);
  StateSpace free(ss.a, ss.b, ss.c, MatrixXd::Zero(1, 1), 0.0);
  return lsim(free, u, t, Method::zoh, x0);
}

}  // namespace microrov::lti
