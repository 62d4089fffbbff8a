// Robust cost: the cost of a PI gain pair over an ensemble of plants (sampled vehicles, their
// linearisations, or any family of cost functions), aggregated into one number an optimiser
// minimises: the mean, the worst case, or the conditional value at risk (CVaR) of the sample
// costs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "microrov/tune/evaluator.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/params.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/uncertainty.hpp"

namespace microrov::tune {

// How sample costs aggregate: "mean", "worst" (the max) or "cvar:ALPHA".
struct Aggregate {
  enum class Kind { mean, worst, cvar };
  Kind kind = Kind::mean;
  double alpha = 0.0;  // cvar only: the level, 0 <= alpha < 1
};

// "mean", "worst", "cvar:ALPHA" with ALPHA a number in [0, 1) (cvar:0 is the mean; as ALPHA
// approaches 1 CVaR becomes the worst case, which is spelled "worst"). Throws
// std::invalid_argument naming the text for anything else ("median", "cvar:1.5", "cvar:x").
Aggregate parse_aggregate(const std::string& text);
// The inverse of parse_aggregate: "mean", "worst", "cvar:0.9" (the shortest text that parses back
// to the same alpha).
std::string to_string(const Aggregate& a);

// CVaR at level alpha of N equally likely costs (Rockafellar and Uryasev 2002): the mean of the
// worst (1 - alpha) fraction of the distribution, min over t of t + E[(c - t)+] / (1 - alpha).
// With the costs sorted worst first, the first floor((1 - alpha) N) count fully and the next one
// with the remaining fraction, so it is exact for any N: the mean at alpha = 0, the worst cost
// once (1 - alpha) N <= 1. A (1 - alpha) N within 1e-9 of an integer is taken as that integer,
// so that cvar:0.9 of 20 costs is the mean of exactly the worst two.
double cvar(std::span<const double> costs, double alpha);
// The aggregate of the costs; throws std::invalid_argument for no costs. Costs that are not
// finite count as the divergence cost of a loop diverging at once (tune/cost.hpp), so the result
// is always finite for finite inputs and never NaN.
double aggregate(std::span<const double> costs, const Aggregate& a);

// The closed-loop cost of one plant (an evaluator: LinearEvaluator, NonlinearEvaluator, or any
// pure function of the gains that is safe to call from several threads at once).
using PlantCost = std::function<double(double, double)>;

// The aggregate cost of the gains over an ensemble of plant costs. Copies share the (immutable)
// ensemble, so the copies pagmo makes of a problem are cheap. Thread-safe when the plant costs
// are: it holds no mutable state.
class RobustCost {
 public:
  // Throws std::invalid_argument for an empty ensemble or an empty plant cost.
  RobustCost(std::vector<PlantCost> plants, Aggregate a);
  double operator()(double kp, double ki) const;
  // Each plant's cost of the gains, in ensemble order (non-finite costs replaced as in aggregate).
  std::vector<double> costs(double kp, double ki) const;
  std::size_t size() const { return plants_->size(); }
  const Aggregate& how() const { return a_; }

 private:
  std::shared_ptr<const std::vector<PlantCost>> plants_;
  Aggregate a_;
};

// A seeded ensemble of sampled vehicles (vehicle/uncertainty.hpp): sample i is fixed by
// (seed, size, i).
struct Ensemble {
  vehicle::Uncertainty uncertainty;
  vehicle::EnsembleDesign design;
  std::vector<vehicle::VehicleSample> samples;
  std::vector<vehicle::VehicleParams> vehicles() const;
};
// Throws std::invalid_argument for size 0 or an uncertainty without parameters.
Ensemble make_ensemble(const vehicle::VehicleParams& nominal, const vehicle::Uncertainty& u, std::size_t size, std::uint64_t seed);

// One LinearEvaluator per vehicle on the tuned axis's small-signal model about depth_m
// (vehicle::linearize: heave z/u_heave, yaw psi/u_yaw). Throws std::invalid_argument naming the
// vehicle's index when one cannot be linearised or its model cannot be evaluated.
std::vector<PlantCost> linear_plants(const std::vector<vehicle::VehicleParams>& vehicles, vehicle::Axis axis, const StepExperiment& e,
                                     double depth_m = 1.0);
// One NonlinearEvaluator per vehicle (the step, trim depth and other loop's gains as its own).
std::vector<PlantCost> nonlinear_plants(const std::vector<vehicle::VehicleParams>& vehicles, vehicle::Axis axis, const StepExperiment& e,
                                        double step, double depth_m = 1.0, vehicle::PiGains other_loop = {0.0, 0.0});

// Mean, worst and 95th percentile (linear interpolation between order statistics, as
// numpy's default) of sample costs: the summary of the best gains over an ensemble.
struct CostSummary {
  double mean, worst, p95;
};
CostSummary summarize(std::span<const double> costs);

}  // namespace microrov::tune
