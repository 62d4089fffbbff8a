// The Marine Predators Algorithm (Faramarzi et al. 2020) as a pagmo2 user-defined algorithm,
// faithful to the authors' MATLAB code: elite matrix, three phases by iteration thirds (strict
// inequalities), Brownian and Levy (Mantegna, beta = 1.5) moves, P = 0.5, FADs = 0.2, marine
// memory (greedy per slot, ties to the new position), saturation to the bounds before every
// evaluation, two evaluations per agent per iteration (2 N T in all, counting pagmo's initial
// evaluation of the population as the first pass).
//
// With a batch fitness evaluator (set_bfe) each pass evaluates all N positions as one batch
// (pagmo::bfe: threads by default, any user-defined bfe such as one over processes) instead of
// one by one; the positions, the order in which the best and the marine memory are updated and so
// the results are the same bit for bit, provided the problem's fitness is a pure function.
#pragma once

#include <optional>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/rng.hpp>
#include <random>
#include <string>
#include <vector>

namespace microrov::tune {

class Mpa {
 public:
  enum class Phase { one, two, three };

  explicit Mpa(unsigned iterations = 50u, unsigned seed = pagmo::random_device::next(), double p = 0.5,
               double fads = 0.2, double beta = 1.5);

  pagmo::population evolve(pagmo::population pop) const;

  void set_seed(unsigned seed);
  // Evaluate each pass's positions as one batch through b (pagmo::bfe{} is pagmo's default_bfe:
  // the problem's batch_fitness, else threads for a problem that is thread-safe enough).
  void set_bfe(const pagmo::bfe& b) { bfe_ = b; }
  bool has_bfe() const { return bfe_.has_value(); }
  unsigned get_seed() const { return seed_; }
  std::string get_name() const { return "MPA: Marine Predators Algorithm"; }
  std::string get_extra_info() const;

  // Best fitness after each iteration of the last evolve() (the convergence curve).
  const std::vector<double>& get_log() const { return log_; }

  // Mantegna's sigma_u for the Levy exponent beta (0.6965745026 for 1.5).
  static double levy_sigma(double beta);
  // Adaptive step size CF(t) = (1 - t/T)^(2 t / T).
  static double cf(unsigned t, unsigned iterations);
  // Phase of iteration t (0-based) of T: one for t < T/3, two for T/3 < t < 2T/3, three otherwise.
  static Phase phase(unsigned t, unsigned iterations);

 private:
  unsigned iterations_;
  double p_, fads_, beta_;
  unsigned seed_;
  std::optional<pagmo::bfe> bfe_;
  mutable std::mt19937 engine_;
  mutable std::vector<double> log_;
};

}  // namespace microrov::tune
