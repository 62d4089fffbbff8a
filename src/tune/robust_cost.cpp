#include "microrov/tune/robust_cost.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "microrov/tune/cost.hpp"
#include "microrov/vehicle/linearize.hpp"

namespace microrov::tune {

namespace {

constexpr const char* aggregate_help = "use mean, worst or cvar:ALPHA with 0 <= ALPHA < 1";

double finite_or_divergent(double c) { return std::isfinite(c) ? c : divergence_cost(0.0, 1.0); }

}  // namespace

Aggregate parse_aggregate(const std::string& text) {
  if (text == "mean") return {Aggregate::Kind::mean, 0.0};
  if (text == "worst") return {Aggregate::Kind::worst, 0.0};
  const std::string prefix = "cvar:";
  if (text.rfind(prefix, 0) == 0) {
    const char* first = text.data() + prefix.size();
    const char* last = text.data() + text.size();
    double alpha = 0.0;
    const auto [end, ec] = std::from_chars(first, last, alpha);
    if (ec != std::errc{} || end != last || first == last)
      throw std::invalid_argument("'" + text + "': the CVaR level is not a number; " + aggregate_help);
    if (!(alpha >= 0.0 && alpha < 1.0))
      throw std::invalid_argument("'" + text + "': the CVaR level must be in [0, 1) (the limit 1 is 'worst'); " + aggregate_help);
    return {Aggregate::Kind::cvar, alpha};
  }
  throw std::invalid_argument("'" + text + "' is not an aggregate; " + aggregate_help);
}

std::string to_string(const Aggregate& a) {
  switch (a.kind) {
    case Aggregate::Kind::mean: return "mean";
    case Aggregate::Kind::worst: return "worst";
    case Aggregate::Kind::cvar: {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, a.alpha);
      return "cvar:" + std::string(buf, r.ptr);
    }
  }
  return "mean";
}

double cvar(std::span<const double> costs, double alpha) {
  if (costs.empty()) throw std::invalid_argument("cvar: no costs");
  if (!(alpha >= 0.0 && alpha < 1.0)) throw std::invalid_argument("cvar: the level alpha must be in [0, 1)");
  std::vector<double> c(costs.begin(), costs.end());
  for (double& v : c) v = finite_or_divergent(v);
  std::sort(c.begin(), c.end(), std::greater<>());
  const double n = static_cast<double>(c.size());
  // The tail's mass in samples: (1 - alpha) N, at least the one sample a level below 1 keeps.
  double tail = (1.0 - alpha) * n;
  const double whole = std::round(tail);
  if (std::abs(tail - whole) <= 1e-9 * std::max(1.0, whole)) tail = whole;
  if (tail <= 1.0) return c.front();
  const auto full = static_cast<std::size_t>(std::floor(tail));
  double sum = 0.0;
  for (std::size_t i = 0; i < full; ++i) sum += c[i];
  const double fraction = tail - static_cast<double>(full);
  if (fraction > 0.0 && full < c.size()) sum += fraction * c[full];
  return sum / tail;
}

double aggregate(std::span<const double> costs, const Aggregate& a) {
  if (costs.empty()) throw std::invalid_argument("aggregate: no costs");
  switch (a.kind) {
    case Aggregate::Kind::mean: {
      double sum = 0.0;
      for (double c : costs) sum += finite_or_divergent(c);
      return sum / static_cast<double>(costs.size());
    }
    case Aggregate::Kind::worst: {
      double worst = finite_or_divergent(costs.front());
      for (double c : costs) worst = std::max(worst, finite_or_divergent(c));
      return worst;
    }
    case Aggregate::Kind::cvar: return cvar(costs, a.alpha);
  }
  throw std::logic_error("aggregate: unknown kind");
}

RobustCost::RobustCost(std::vector<PlantCost> plants, Aggregate a) : a_(a) {
  if (plants.empty()) throw std::invalid_argument("RobustCost: the ensemble is empty");
  for (const PlantCost& p : plants)
    if (!p) throw std::invalid_argument("RobustCost: a plant cost is empty");
  if (a.kind == Aggregate::Kind::cvar && !(a.alpha >= 0.0 && a.alpha < 1.0))
    throw std::invalid_argument("RobustCost: the CVaR level must be in [0, 1)");
  plants_ = std::make_shared<const std::vector<PlantCost>>(std::move(plants));
}

std::vector<double> RobustCost::costs(double kp, double ki) const {
  std::vector<double> c;
  c.reserve(plants_->size());
  for (const PlantCost& p : *plants_) c.push_back(finite_or_divergent(p(kp, ki)));
  return c;
}

double RobustCost::operator()(double kp, double ki) const { return aggregate(costs(kp, ki), a_); }

std::vector<vehicle::VehicleParams> Ensemble::vehicles() const {
  std::vector<vehicle::VehicleParams> v;
  v.reserve(samples.size());
  for (const vehicle::VehicleSample& s : samples) v.push_back(s.params);
  return v;
}

Ensemble make_ensemble(const vehicle::VehicleParams& nominal, const vehicle::Uncertainty& u, std::size_t size, std::uint64_t seed) {
  if (size == 0) throw std::invalid_argument("ensemble: at least one sample");
  if (u.parameters.empty()) throw std::invalid_argument("ensemble: the uncertainty (" + u.source + ") has no parameters");
  Ensemble e;
  e.uncertainty = u;
  e.design = vehicle::design(u, size, seed);
  e.samples.reserve(size);
  for (std::size_t i = 0; i < size; ++i) e.samples.push_back(vehicle::sample(nominal, u, e.design, i));
  return e;
}

std::vector<PlantCost> linear_plants(const std::vector<vehicle::VehicleParams>& vehicles, vehicle::Axis axis, const StepExperiment& e,
                                     double depth_m) {
  std::vector<PlantCost> plants;
  plants.reserve(vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    try {
      const vehicle::LinearModels m = vehicle::linearize(vehicles[i], depth_m);
      plants.emplace_back(LinearEvaluator(axis == vehicle::Axis::heave ? m.heave : m.yaw, e));
    } catch (const std::exception& ex) {
      throw std::invalid_argument("vehicle " + std::to_string(i) + " of the ensemble: no linear model of the " +
                                  (axis == vehicle::Axis::heave ? "heave" : "yaw") + " loop: " + ex.what());
    }
  }
  return plants;
}

std::vector<PlantCost> nonlinear_plants(const std::vector<vehicle::VehicleParams>& vehicles, vehicle::Axis axis, const StepExperiment& e,
                                        double step, double depth_m, vehicle::PiGains other_loop) {
  std::vector<PlantCost> plants;
  plants.reserve(vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    try {
      plants.emplace_back(NonlinearEvaluator(vehicles[i], axis, e, step, depth_m, other_loop));
    } catch (const std::exception& ex) {
      throw std::invalid_argument("vehicle " + std::to_string(i) + " of the ensemble: " + ex.what());
    }
  }
  return plants;
}

CostSummary summarize(std::span<const double> costs) {
  if (costs.empty()) throw std::invalid_argument("summarize: no costs");
  std::vector<double> c(costs.begin(), costs.end());
  for (double& v : c) v = finite_or_divergent(v);
  double sum = 0.0;  // in ensemble order, as aggregate's mean sums
  for (double v : c) sum += v;
  std::sort(c.begin(), c.end());
  const double pos = 0.95 * static_cast<double>(c.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, c.size() - 1);
  const double p95 = c[lo] + (pos - static_cast<double>(lo)) * (c[hi] - c[lo]);
  return {sum / static_cast<double>(c.size()), c.back(), p95};
}

}  // namespace microrov::tune
