// PI tuning as a pagmo2 user-defined problem: minimise cost(kp, ki) inside a box.
#pragma once

#include <functional>
#include <memory>
#include <pagmo/types.hpp>
#include <string>
#include <utility>
#include <vector>

namespace microrov::tune {

// Best cost after each evaluation, shared by the copies pagmo makes of one run's problem.
struct Convergence {
  std::vector<double> best_after_eval;
  void record(double c) { best_after_eval.push_back(best_after_eval.empty() ? c : std::min(best_after_eval.back(), c)); }
};

struct PiTuningProblem {
  std::function<double(double, double)> cost;  // must be safe to call from several threads
  double kp_lo = 0.0, kp_hi = 1.0, ki_lo = 0.0, ki_hi = 1.0;
  std::shared_ptr<Convergence> convergence;    // optional

  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {{kp_lo, ki_lo}, {kp_hi, ki_hi}}; }
  std::string get_name() const { return "PI tuning (kp, ki)"; }
};

}  // namespace microrov::tune
