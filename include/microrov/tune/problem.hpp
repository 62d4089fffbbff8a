// PI tuning as a pagmo2 user-defined problem: minimise cost(kp, ki) inside a box.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <pagmo/bfe.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>
#include <string>
#include <utility>
#include <vector>

namespace microrov::tune {

// Best cost after each evaluation, shared by the copies pagmo makes of one run's problem. Safe to
// record from several threads; the order is the order of the calls (see ConvergenceBfe for
// batches).
struct Convergence {
  std::vector<double> best_after_eval;
  void record(double c) {
    const std::lock_guard<std::mutex> lock(mutex_);
    best_after_eval.push_back(best_after_eval.empty() ? c : std::min(best_after_eval.back(), c));
  }

 private:
  std::mutex mutex_;
};

struct PiTuningProblem {
  std::function<double(double, double)> cost;  // must be a pure function, safe to call from several threads
  double kp_lo = 0.0, kp_hi = 1.0, ki_lo = 0.0, ki_hi = 1.0;
  std::shared_ptr<Convergence> convergence;    // optional

  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {{kp_lo, ki_lo}, {kp_hi, ki_hi}}; }
  std::string get_name() const { return "PI tuning (kp, ki)"; }
  // The cost is pure and the convergence record is locked: fitness may be called concurrently on
  // one object, which lets a thread bfe share the problem instead of copying it per task.
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
};

// The batch evaluator of a tuning run: evaluates through `inner` (pagmo's default: threads; a bfe
// over processes plugs in here the same way) on a copy of the problem that records nothing, then
// records the batch's costs in batch order into the problem's convergence. The convergence curve
// is so the serial one, whatever order or place the inner evaluator evaluates in, and the run's
// evaluation count is the serial one too.
class ConvergenceBfe {
 public:
  ConvergenceBfe() = default;
  explicit ConvergenceBfe(pagmo::bfe inner) : inner_(std::move(inner)) {}
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const;
  std::string get_name() const { return "convergence-recording " + inner_.get_name(); }
  pagmo::thread_safety get_thread_safety() const { return inner_.get_thread_safety(); }
  const pagmo::bfe& inner() const { return inner_; }

 private:
  pagmo::bfe inner_;
};

}  // namespace microrov::tune
