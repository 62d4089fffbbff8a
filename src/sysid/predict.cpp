#include "microrov/sysid/predict.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace microrov::sysid {

namespace {

// One term num/den applied to a signal.
struct Channel {
  Poly num, den;
  const std::vector<double>* x;
};

Poly trimmed_sub(const Poly& a, const Poly& b) {
  Poly r(std::max(a.size(), b.size()), 0.0);
  for (std::size_t k = 0; k < a.size(); ++k) r[k] += a[k];
  for (std::size_t k = 0; k < b.size(); ++k) r[k] -= b[k];
  while (r.size() > 1 && r.back() == 0.0) r.pop_back();
  return r;
}

void check_inputs(const PolyModel& m, const IdData& d) {
  d.validate();
  if (d.inputs() != m.inputs())
    throw std::invalid_argument(d.where() + "the model has " + std::to_string(m.inputs()) + " input(s), the data " +
                                std::to_string(d.inputs()));
}

std::vector<double> run(const std::vector<Channel>& ch, std::size_t n, const std::vector<double>* y, InitialCondition ic) {
  std::vector<double> out(n, 0.0);
  for (const Channel& c : ch) {
    const std::vector<double> part = filter(c.num, c.den, *c.x);
    for (std::size_t k = 0; k < n; ++k) out[k] += part[k];
  }
  if (ic == InitialCondition::zero || y == nullptr || n == 0) return out;
  // Free responses 1/den applied to unit pulses at t = 0 .. L-1 span every effect of the signals
  // before the record (L = the longer of num and den, less one) for each distinct denominator.
  std::vector<std::pair<Poly, std::size_t>> groups;
  for (const Channel& c : ch) {
    const std::size_t len = std::max(c.num.size(), c.den.size()) - 1;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == c.den; });
    if (it == groups.end()) groups.emplace_back(c.den, len);
    else it->second = std::max(it->second, len);
  }
  std::size_t cols = 0;
  for (const auto& g : groups) cols += g.second;
  cols = std::min(cols, n / 2);
  if (cols == 0) return out;
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(cols));
  std::size_t col = 0;
  std::vector<double> pulse(n, 0.0), h;
  for (const auto& g : groups) {
    for (std::size_t j = 0; j < g.second && col < cols; ++j, ++col) {
      std::fill(pulse.begin(), pulse.end(), 0.0);
      pulse[j] = 1.0;
      h = filter({1.0}, g.first, pulse);
      for (std::size_t k = 0; k < n; ++k) basis(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(col)) = h[k];
    }
  }
  Eigen::VectorXd r(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) r(static_cast<Eigen::Index>(k)) = (*y)[k] - out[k];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(basis);
  qr.setThreshold(1e-10);
  const Eigen::VectorXd x0 = qr.solve(r);
  if (!x0.allFinite()) return out;
  const Eigen::VectorXd free = basis * x0;
  for (std::size_t k = 0; k < n; ++k) out[k] += free(static_cast<Eigen::Index>(k));
  return out;
}

}  // namespace

std::vector<double> simulate(const PolyModel& m, const std::vector<std::vector<double>>& u) {
  if (u.size() != m.inputs()) throw std::invalid_argument("simulate: one signal per model input is required");
  std::vector<Channel> ch;
  for (std::size_t i = 0; i < m.inputs(); ++i) {
    if (u[i].size() != u.front().size()) throw std::invalid_argument("simulate: inputs differ in length");
    ch.push_back({m.b[i], conv(m.a, m.f[i]), &u[i]});
  }
  return run(ch, u.empty() ? 0 : u.front().size(), nullptr, InitialCondition::zero);
}

std::vector<double> predict(const PolyModel& m, const IdData& data, int horizon, InitialCondition ic) {
  check_inputs(m, data);
  if (horizon < 1) throw std::invalid_argument("predict: the horizon must be >= 1 sample");
  const std::size_t n = data.size();
  std::vector<Channel> ch;
  if (horizon == infinite_horizon || static_cast<std::size_t>(horizon) >= n) {
    for (std::size_t i = 0; i < m.inputs(); ++i) ch.push_back({m.b[i], conv(m.a, m.f[i]), &data.u[i]});
    return run(ch, n, &data.y, ic);
  }
  // First K terms of the impulse response of H = C/A.
  std::vector<double> pulse(static_cast<std::size_t>(horizon), 0.0);
  pulse[0] = 1.0;
  const Poly hk = filter(m.c, m.a, pulse);
  for (std::size_t i = 0; i < m.inputs(); ++i) ch.push_back({conv(hk, m.b[i]), conv(m.c, m.f[i]), &data.u[i]});
  const Poly wy = trimmed_sub(m.c, conv(hk, m.a));  // C - H_K A: starts with 0, so strictly causal in y
  if (!(wy.size() == 1 && wy[0] == 0.0)) ch.push_back({wy, m.c, &data.y});
  return run(ch, n, &data.y, ic);
}

std::vector<double> prediction_errors(const PolyModel& m, const IdData& data, InitialCondition ic) {
  const std::vector<double> yhat = predict(m, data, 1, ic);
  std::vector<double> e(yhat.size());
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = data.y[k] - yhat[k];
  return e;
}

}  // namespace microrov::sysid
