#include "microrov/tune/evaluator.hpp"

#include <cmath>
#include <stdexcept>

#include "microrov/control/pi.hpp"
#include "microrov/lti/discretize.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::tune {

namespace {
constexpr double divergence_bound = 1e4;  // |y| beyond this many step heights: the loop diverges

void check_experiment(const StepExperiment& e) {
  if (!(e.horizon_s > 0.0) || !(e.dt > 0.0) || e.dt > e.horizon_s)
    throw std::invalid_argument("step experiment: need 0 < dt <= horizon");
  if (!(e.output_limit > 0.0)) throw std::invalid_argument("step experiment: output limit must be positive");
}

control::PiConfig<double> pi_config(double kp, double ki, const StepExperiment& e) {
  control::PiConfig<double> c;
  c.kp = kp;
  c.ki = ki;
  c.ts = e.dt;
  c.out_min = -e.output_limit;
  c.out_max = e.output_limit;
  return c;
}
}  // namespace

LinearEvaluator::LinearEvaluator(const lti::TransferFunction& plant, const StepExperiment& e) : e_(e) {
  check_experiment(e);
  if (plant.is_discrete() || !plant.is_proper()) throw std::invalid_argument("LinearEvaluator: plant must be continuous and proper");
  if (plant.order() < 1 || plant.order() > 8) throw std::invalid_argument("LinearEvaluator: plant order must be 1 to 8");
  const lti::StateSpace d = lti::c2d(lti::tf2ss(plant), e.dt);
  n_ = static_cast<int>(d.order());
  a_.resize(static_cast<std::size_t>(n_ * n_));
  b_.resize(static_cast<std::size_t>(n_));
  c_.resize(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) a_[static_cast<std::size_t>(i * n_ + j)] = d.a(i, j);
    b_[static_cast<std::size_t>(i)] = d.b(i, 0);
    c_[static_cast<std::size_t>(i)] = d.c(0, i);
  }
  d_ = d.d(0, 0);
}

namespace {

// The closed loop with the plant order and the cost fixed at compile time: the inner loop is a
// handful of multiply-adds, which is what makes a campaign of 10^5 evaluations take a second.
template <int N, Cost C, class Sink>
double run_fixed(const double* a, const double* b, const double* c, double d, const StepExperiment& e, double kp,
                 double ki, Sink&& sink) {
  control::Pi<double> pi(pi_config(kp, ki, e));
  double x[N] = {};
  const auto steps = static_cast<long>(std::floor(e.horizon_s / e.dt + 1e-9));
  double cost = 0.0;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * e.dt;
    // The output before the controller acts on this sample (strictly proper plants: d = 0, so
    // there is no algebraic loop; a biproper plant sees the previous command, a one-sample lag).
    double y = d * pi.output();
    for (int i = 0; i < N; ++i) y += c[i] * x[i];
    if (!(std::abs(y) < divergence_bound)) return divergence_cost(t, e.horizon_s);
    const double u = pi.update(1.0, y);
    sink(t, y, u);
    cost += integrand(C, t, 1.0 - y);
    double next[N];
    for (int i = 0; i < N; ++i) {
      double acc = b[i] * u;
      for (int j = 0; j < N; ++j) acc += a[i * N + j] * x[j];
      next[i] = acc;
    }
    for (int i = 0; i < N; ++i) x[i] = next[i];
  }
  cost *= e.dt;
  return std::isfinite(cost) ? cost : divergence_cost(e.horizon_s, e.horizon_s);
}

template <int N, class Sink>
double run_order(const double* a, const double* b, const double* c, double d, const StepExperiment& e, double kp, double ki,
                 Sink&& sink) {
  switch (e.cost) {
    case Cost::itae: return run_fixed<N, Cost::itae>(a, b, c, d, e, kp, ki, sink);
    case Cost::iae: return run_fixed<N, Cost::iae>(a, b, c, d, e, kp, ki, sink);
    case Cost::ise: return run_fixed<N, Cost::ise>(a, b, c, d, e, kp, ki, sink);
    case Cost::itse: return run_fixed<N, Cost::itse>(a, b, c, d, e, kp, ki, sink);
    case Cost::engineered: return run_fixed<N, Cost::itae>(a, b, c, d, e, kp, ki, sink);
  }
  return divergence_cost(0.0, e.horizon_s);
}

// Without saturation and with a strictly proper plant the loop is linear: z = [x; I] obeys
// z[k+1] = M z[k] + g with M = [[A - kp B C, B], [-ki dt C, 1]], g = [kp B; ki dt], and the error is
// e[k] = 1 - C x[k] — exactly what control::Pi computes when it never saturates. Stepping four
// samples at a time (z[k+4] = M^4 z[k] + g4, each e[k+j] a dot product with z[k]) takes the long
// chain of dependent multiply-adds off the critical path.
template <int N, Cost C>
double run_linear(const double* a, const double* b, const double* c, const StepExperiment& e, double kp, double ki) {
  constexpr int M = N + 1;
  const double dt = e.dt;
  double m[M][M] = {}, g[M] = {};
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) m[i][j] = a[i * N + j] - kp * b[i] * c[j];
    m[i][N] = b[i];
    g[i] = kp * b[i];
  }
  for (int j = 0; j < N; ++j) m[N][j] = -ki * dt * c[j];
  m[N][N] = 1.0;
  g[N] = ki * dt;
  // h[j] = [C 0] M^j and offsets q[j] = [C 0] (M^(j-1) + ... + I) g, for j = 0..3; then M^4, g4.
  double h[4][M] = {}, q[4] = {}, p[M][M], pg[M];  // p = M^j, pg = (M^(j-1) + ... + I) g
  for (int i = 0; i < M; ++i) {
    for (int j = 0; j < M; ++j) p[i][j] = i == j ? 1.0 : 0.0;
    pg[i] = 0.0;
  }
  for (int s = 0; s < 4; ++s) {
    for (int j = 0; j < M; ++j) {
      double acc = 0.0;
      for (int i = 0; i < N; ++i) acc += c[i] * p[i][j];
      h[s][j] = acc;
    }
    for (int i = 0; i < N; ++i) q[s] += c[i] * pg[i];
    double np[M][M], npg[M];
    for (int i = 0; i < M; ++i) {
      npg[i] = g[i];
      for (int j = 0; j < M; ++j) {
        double acc = 0.0;
        for (int k = 0; k < M; ++k) acc += m[i][k] * p[k][j];
        np[i][j] = acc;
        npg[i] += m[i][j] * pg[j];
      }
    }
    for (int i = 0; i < M; ++i) {
      pg[i] = npg[i];
      for (int j = 0; j < M; ++j) p[i][j] = np[i][j];
    }
  }
  double z[M] = {};
  const auto steps = static_cast<long>(std::floor(e.horizon_s / dt + 1e-9));
  double cost = 0.0;
  for (long k = 0; k <= steps; k += 4) {
    for (int s = 0; s < 4 && k + s <= steps; ++s) {
      double y = q[s];
      for (int j = 0; j < M; ++j) y += h[s][j] * z[j];
      const double t = static_cast<double>(k + s) * dt;
      if (!(std::abs(y) < divergence_bound)) return divergence_cost(t, e.horizon_s);
      cost += integrand(C, t, 1.0 - y);
    }
    double nz[M];
    for (int i = 0; i < M; ++i) {
      double acc = pg[i];
      for (int j = 0; j < M; ++j) acc += p[i][j] * z[j];
      nz[i] = acc;
    }
    for (int i = 0; i < M; ++i) z[i] = nz[i];
  }
  cost *= dt;
  return std::isfinite(cost) ? cost : divergence_cost(e.horizon_s, e.horizon_s);
}

template <int N>
double linear_order(const double* a, const double* b, const double* c, const StepExperiment& e, double kp, double ki) {
  switch (e.cost) {
    case Cost::itae: return run_linear<N, Cost::itae>(a, b, c, e, kp, ki);
    case Cost::iae: return run_linear<N, Cost::iae>(a, b, c, e, kp, ki);
    case Cost::ise: return run_linear<N, Cost::ise>(a, b, c, e, kp, ki);
    case Cost::itse: return run_linear<N, Cost::itse>(a, b, c, e, kp, ki);
    case Cost::engineered: return run_linear<N, Cost::itae>(a, b, c, e, kp, ki);
  }
  return divergence_cost(0.0, e.horizon_s);
}

}  // namespace

template <class Sink>
double LinearEvaluator::run(double kp, double ki, Sink&& sink) const {
  if (!std::isfinite(kp) || !std::isfinite(ki)) return divergence_cost(0.0, e_.horizon_s);
  const double *a = a_.data(), *b = b_.data(), *c = c_.data();
  switch (n_) {
    case 1: return run_order<1>(a, b, c, d_, e_, kp, ki, sink);
    case 2: return run_order<2>(a, b, c, d_, e_, kp, ki, sink);
    case 3: return run_order<3>(a, b, c, d_, e_, kp, ki, sink);
    case 4: return run_order<4>(a, b, c, d_, e_, kp, ki, sink);
    case 5: return run_order<5>(a, b, c, d_, e_, kp, ki, sink);
    case 6: return run_order<6>(a, b, c, d_, e_, kp, ki, sink);
    case 7: return run_order<7>(a, b, c, d_, e_, kp, ki, sink);
    case 8: return run_order<8>(a, b, c, d_, e_, kp, ki, sink);
  }
  throw std::logic_error("LinearEvaluator: plant order above 8");
}

double LinearEvaluator::operator()(double kp, double ki) const {
  if (e_.cost == Cost::engineered) {
    if (!std::isfinite(kp) || !std::isfinite(ki)) return divergence_cost(0.0, e_.horizon_s);
    const EngineeredTerms r = engineered_terms(kp, ki);
    const double c = r.total();
    return std::isfinite(c) ? c : divergence_cost(e_.horizon_s, e_.horizon_s);
  }
  if (std::isinf(e_.output_limit) && d_ == 0.0 && std::isfinite(kp) && std::isfinite(ki)) {
    const double *a = a_.data(), *b = b_.data(), *c = c_.data();
    switch (n_) {
      case 1: return linear_order<1>(a, b, c, e_, kp, ki);
      case 2: return linear_order<2>(a, b, c, e_, kp, ki);
      case 3: return linear_order<3>(a, b, c, e_, kp, ki);
      case 4: return linear_order<4>(a, b, c, e_, kp, ki);
      default: break;
    }
  }
  return run(kp, ki, [](double, double, double) {});
}

double LinearEvaluator::saturating(double kp, double ki) const {
  return run(kp, ki, [](double, double, double) {});
}

EngineeredTerms LinearEvaluator::engineered_terms(double kp, double ki) const {
  std::vector<double> t, y, u;
  const std::size_t n = static_cast<std::size_t>(std::floor(e_.horizon_s / e_.dt + 1e-9)) + 1;
  t.reserve(n);
  y.reserve(n);
  u.reserve(n);
  StepExperiment itae = e_;
  itae.cost = Cost::itae;
  const double limit = e_.output_limit;
  const auto sink = [&](double tt, double yy, double uu) {
    t.push_back(tt);
    y.push_back(yy);
    u.push_back(std::isfinite(limit) ? uu / limit : 0.0);
  };
  double cost = 0.0;
  const double *a = a_.data(), *b = b_.data(), *c = c_.data();
  switch (n_) {
    case 1: cost = run_order<1>(a, b, c, d_, itae, kp, ki, sink); break;
    case 2: cost = run_order<2>(a, b, c, d_, itae, kp, ki, sink); break;
    case 3: cost = run_order<3>(a, b, c, d_, itae, kp, ki, sink); break;
    case 4: cost = run_order<4>(a, b, c, d_, itae, kp, ki, sink); break;
    case 5: cost = run_order<5>(a, b, c, d_, itae, kp, ki, sink); break;
    case 6: cost = run_order<6>(a, b, c, d_, itae, kp, ki, sink); break;
    case 7: cost = run_order<7>(a, b, c, d_, itae, kp, ki, sink); break;
    case 8: cost = run_order<8>(a, b, c, d_, itae, kp, ki, sink); break;
    default: throw std::logic_error("LinearEvaluator: plant order above 8");
  }
  if (t.size() != n) {  // diverged: the divergence cost alone
    EngineeredTerms r;
    r.itae = cost;
    return r;
  }
  return tune::engineered_terms(e_.engineered, kp, cost, t, y, u);
}

void LinearEvaluator::response(double kp, double ki, std::vector<double>& t, std::vector<double>& y, std::vector<double>& u) const {
  t.clear();
  y.clear();
  u.clear();
  run(kp, ki, [&](double tt, double yy, double uu) {
    t.push_back(tt);
    y.push_back(yy);
    u.push_back(uu);
  });
}

NonlinearEvaluator::NonlinearEvaluator(const vehicle::VehicleParams& p, vehicle::Axis axis, const StepExperiment& e,
                                       double step, double depth_m, vehicle::PiGains other_loop, Integration integration)
    : p_(p), axis_(axis), e_(e), step_(step), depth_(depth_m), other_(other_loop) {
  check_experiment(e);
  if (!(std::abs(step) > 0.0)) throw std::invalid_argument("NonlinearEvaluator: step must be non-zero");
  p_.depth_sensor.enabled = false;
  p_.gyro.enabled = false;
  p_.control_rate_hz = 1.0 / e.dt;
  if (integration == Integration::fast_step) p_.internal_step_s = vehicle::fast_step(p_);
  vehicle::validate(p_, "NonlinearEvaluator");
}

template <class Sink>
double NonlinearEvaluator::run(double kp, double ki, Sink&& sink) const {
  if (!std::isfinite(kp) || !std::isfinite(ki)) return divergence_cost(0.0, e_.horizon_s);
  vehicle::Simulator sim(p_, 1);
  const bool heave_axis = axis_ == vehicle::Axis::heave;
  const vehicle::Commands hold = sim.settle(depth_, 0.0);
  const vehicle::PiGains hg = heave_axis ? vehicle::PiGains{kp, ki} : other_;
  const vehicle::PiGains yg = heave_axis ? other_ : vehicle::PiGains{kp, ki};
  StepExperiment hl = e_, yl = e_;
  hl.output_limit = p_.vertical.max_command_units;
  yl.output_limit = p_.rear.max_command_units;
  control::Pi<double> heave(pi_config(hg.kp, hg.ki, hl)), yaw(pi_config(yg.kp, yg.ki, yl));
  const double u_hold = heave_axis ? hold.vertical : (hold.left - hold.right) / 2.0;
  heave.reset(hold.vertical);
  yaw.reset((hold.left - hold.right) / 2.0);
  const double z_sp = depth_ + (heave_axis ? step_ : 0.0);
  const double psi_sp = heave_axis ? 0.0 : step_;
  const Cost integral = e_.cost == Cost::engineered ? Cost::itae : e_.cost;
  const auto steps = static_cast<long>(std::floor(e_.horizon_s / e_.dt + 1e-9));
  double cost = 0.0;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * e_.dt;
    const vehicle::Measurement m = sim.measure();
    const double err = heave_axis ? (z_sp - m.depth_m) / step_ : (psi_sp - m.yaw_rad) / step_;
    if (!(std::abs(err) < divergence_bound)) return divergence_cost(t, e_.horizon_s);
    const double uh = heave.update(z_sp, m.depth_m), uy = yaw.update(psi_sp, m.yaw_rad);
    sim.set_commands(vehicle::mix(uh, uy));
    sink(t, 1.0 - err, (heave_axis ? uh : uy) - u_hold);
    cost += integrand(integral, t, err) * e_.dt;
    if (k < steps) sim.advance(e_.dt);
  }
  return std::isfinite(cost) ? cost : divergence_cost(e_.horizon_s, e_.horizon_s);
}

double NonlinearEvaluator::operator()(double kp, double ki) const {
  if (e_.cost == Cost::engineered) {
    if (!std::isfinite(kp) || !std::isfinite(ki)) return divergence_cost(0.0, e_.horizon_s);
    const double c = engineered_terms(kp, ki).total();
    return std::isfinite(c) ? c : divergence_cost(e_.horizon_s, e_.horizon_s);
  }
  return run(kp, ki, [](double, double, double) {});
}

EngineeredTerms NonlinearEvaluator::engineered_terms(double kp, double ki) const {
  std::vector<double> t, y, u;
  const std::size_t n = static_cast<std::size_t>(std::floor(e_.horizon_s / e_.dt + 1e-9)) + 1;
  const double limit = axis_ == vehicle::Axis::heave ? p_.vertical.max_command_units : p_.rear.max_command_units;
  const double cost = run(kp, ki, [&](double tt, double yy, double uu) {
    t.push_back(tt);
    y.push_back(yy);
    u.push_back(uu / limit);
  });
  if (t.size() != n) {
    EngineeredTerms r;
    r.itae = cost;
    return r;
  }
  EngineeredCost c = e_.engineered;
  c.step = step_;
  c.command_limit = limit;
  return tune::engineered_terms(c, kp, cost, t, y, u);
}

StepExperiment engineered_experiment(vehicle::Axis axis, const vehicle::VehicleParams& p, StepExperiment e) {
  const bool heave = axis == vehicle::Axis::heave;
  e.cost = Cost::engineered;
  EngineeredCost& c = e.engineered;
  c.step = 0.5;
  c.command_limit = heave ? p.vertical.max_command_units : p.rear.max_command_units;
  c.noise_std = heave ? p.depth_sensor.noise_std_m : p.gyro.noise_std_rad_s / p.gyro.rate_hz;
  c.specs = heave ? control::heave_specs : control::yaw_specs;
  e.output_limit = c.command_limit / c.step;
  return e;
}

}  // namespace microrov::tune
