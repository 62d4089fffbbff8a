#include "microrov/lti/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "microrov/lti/mu.hpp"
#include "peak_search.hpp"
#include "response_evaluator.hpp"

namespace microrov::lti {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

StateSpace channel(const StateSpace& s, Eigen::Index i) {
  return StateSpace(s.a, s.b.col(i), s.c.row(i), s.d.block(i, i, 1, 1), s.ts);
}

// mu's upper bound of M(w) = S(jw) + shift I along the continuous frequency axis (w = inf: D).
struct MuAt {
  mutable detail::ResponseEvaluator s;
  double shift;
  MuBound operator()(double w) const {
    Eigen::MatrixXcd m = s.at_frequency(w);
    m.diagonal().array() += shift;
    return mu_diagonal(m);
  }
};

struct Peak {
  double w;
  MuBound mu;
};

// The largest mu upper bound near a grid maximum w between its neighbours lo and hi.
Peak refine(const MuAt& mu_at, double lo, double w, double hi, Peak best) {
  if (!(lo > 0.0) || !(hi > w) || !(w > lo) || std::isinf(hi)) return best;
  auto f = [&](double x) {
    const MuBound m = mu_at(std::exp(x));
    if (m.upper > best.mu.upper) best = {std::exp(x), m};
    return m.upper;
  };
  detail::refine_peak(f, std::log(lo), std::log(w), std::log(hi), 30);
  return best;
}

// The constant scaling D of the worst frequency applied to the whole frequency axis:
// D (S + shift I) D^-1, whose exact peak gain bounds mu's upper bound at every frequency.
StateSpace scaled(const StateSpace& s, const Eigen::VectorXd& d, double shift) {
  Eigen::MatrixXd dd = d.asDiagonal() * s.d * d.cwiseInverse().asDiagonal();
  dd.diagonal().array() += shift;
  return StateSpace(s.a, s.b * d.cwiseInverse().asDiagonal(), d.asDiagonal() * s.c, dd, s.ts);
}

MultiloopMargin multiloop_continuous(const StateSpace& s, double skew) {
  const double shift = 0.5 * (skew - 1.0);
  const MuAt mu_at{detail::ResponseEvaluator(s), shift};
  // Seed: DC, infinite frequency, the closed-loop poles' frequencies and a grid 20 points per decade
  // spanning them two decades either side.
  std::vector<double> grid{0.0};
  const Eigen::VectorXcd ps = poles(s);
  double lo = inf, hi = 0.0;
  for (const Complex& p : ps) {
    if (std::abs(p) > 0.0) lo = std::min(lo, std::abs(p)), hi = std::max(hi, std::abs(p));
    grid.push_back(std::abs(p));
    if (p.imag() != 0.0) grid.push_back(std::abs(p.imag()));
  }
  if (hi == 0.0) lo = hi = 1.0;
  const double l0 = std::floor(std::log10(lo)) - 2.0, l1 = std::ceil(std::log10(hi)) + 2.0;
  const int n = std::min(300, static_cast<int>(20.0 * (l1 - l0)));
  for (int i = 0; i <= n; ++i) grid.push_back(std::pow(10.0, l0 + (l1 - l0) * i / n));
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  std::vector<double> values(grid.size());
  Peak best{inf, mu_at(inf)};
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const MuBound m = mu_at(grid[i]);
    values[i] = m.upper;
    if (m.upper > best.mu.upper) best = {grid[i], m};
  }
  // Refine the largest local maxima between their neighbours.
  std::vector<std::size_t> maxima;
  for (std::size_t i = 1; i + 1 < grid.size(); ++i)
    if (values[i] >= values[i - 1] && values[i] >= values[i + 1]) maxima.push_back(i);
  std::sort(maxima.begin(), maxima.end(), [&](std::size_t a, std::size_t b) { return values[a] > values[b]; });
  if (maxima.size() > 3) maxima.resize(3);
  for (std::size_t i : maxima) best = refine(mu_at, grid[i - 1], grid[i], grid[i + 1], best);

  // Certify: no frequency exceeds the peak with the worst frequency's scaling held constant.
  MultiloopMargin out;
  for (int round = 0; round < 4 && !out.certified; ++round) {
    const PeakGain g = peak_gain(scaled(s, best.mu.scaling, shift));
    // Where the constant scaling peaks, the free one is at least as good a candidate (a peak that
    // the grid's refinement left a few ulps low is finished here to the Hamiltonian's accuracy).
    const MuBound there = mu_at(g.frequency);
    if (there.upper > best.mu.upper) best = {g.frequency, there};
    if (g.value <= best.mu.upper * (1.0 + 1e-6)) {
      out.certified = true;
      break;
    }
    // The constant scaling is exceeded somewhere: look there with the scaling free.
    if (!std::isinf(g.frequency) && g.frequency > 0.0) best = refine(mu_at, g.frequency / 1.2, g.frequency, g.frequency * 1.2, best);
  }
  out.mu_upper = best.mu.upper;
  out.mu_lower = best.mu.lower;
  out.margin = disk_margin_of(best.mu.upper > 0.0 ? 1.0 / best.mu.upper : inf, skew);
  out.margin.frequency = best.w;
  return out;
}

}  // namespace

MultiloopMargin multiloop_disk_margin(const StateSpace& sensitivity, double skew) {
  if (sensitivity.inputs() != sensitivity.outputs()) throw std::invalid_argument("multiloop disk margin: the sensitivity must be square");
  if (!is_stable(sensitivity)) {
    MultiloopMargin out;
    out.margin = disk_margin_of(0.0, skew);
    out.mu_upper = out.mu_lower = inf;
    out.certified = true;
    return out;
  }
  if (!sensitivity.is_discrete()) return multiloop_continuous(sensitivity, skew);
  MultiloopMargin out = multiloop_continuous(bilinear_to_continuous(sensitivity), skew);
  out.margin.frequency = 2.0 * std::atan(*out.margin.frequency) / sensitivity.ts;
  return out;
}

LoopRobustness robustness(const StateSpace& plant, const StateSpace& controller, double skew) {
  const FeedbackLoop loop = feedback_loop(plant, controller);
  LoopRobustness r;
  r.stable = loop.stable;
  r.poles = loop.poles;
  const Eigen::Index m = plant.outputs();
  for (Eigen::Index i = 0; i < m; ++i) {
    r.input_loop_at_a_time.push_back(loop.stable ? diskmargin_from_sensitivity(channel(loop.input_sensitivity, i), skew) : disk_margin_of(0.0, skew));
    r.output_loop_at_a_time.push_back(loop.stable ? diskmargin_from_sensitivity(channel(loop.output_sensitivity, i), skew) : disk_margin_of(0.0, skew));
  }
  r.input_multiloop = multiloop_disk_margin(loop.input_sensitivity, skew);
  r.output_multiloop = multiloop_disk_margin(loop.output_sensitivity, skew);
  r.sensitivity_peak = hinfnorm(loop.output_sensitivity);
  r.complementary_peak = hinfnorm(loop.complementary);
  r.control_peak = hinfnorm(loop.control);
  return r;
}

}  // namespace microrov::lti
