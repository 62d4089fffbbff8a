// Campaigns: N seeded runs of one optimiser on one tuning problem, at an equal evaluation budget
// for every algorithm, with statistics and convergence curves; runs go in parallel, or one after
// another with each population evaluated as a parallel batch.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/bfe.hpp>

namespace microrov::tune {

// How a campaign uses the cores. Only one level is parallel, so the cores are never oversubscribed.
enum class Parallelism {
  // The runs in parallel threads (CampaignSettings::threads), each evaluating one agent at a time:
  // best for cheap costs (a single LinearEvaluator: the batch would cost more to hand out than to
  // evaluate) and campaigns of at least as many runs as cores.
  runs,
  // The runs one after another, each population evaluated as one batch through
  // CampaignSettings::bfe, for the algorithms that take a bfe (mpa, pso_gen; the others run as
  // `runs`): best for expensive costs (an ensemble, the nonlinear vehicle), where one run already
  // fills the cores. The results are the same as with `runs`, bit for bit.
  batch,
};

struct CampaignSettings {
  std::string algorithm = "mpa";  // mpa, pso, gwo, abc, sa, de, sade, cmaes
  unsigned agents = 50;           // population size N
  unsigned iterations = 50;       // MPA iterations T; the budget of every algorithm is 2 N T evaluations
  unsigned runs = 10;
  double lo = 20.0, hi = 400.0;   // the same bounds for kp and ki, as the paper's Table 3
  std::uint64_t seed = 1;         // run r uses seed + r
  unsigned threads = 0;           // 0: one per core (Parallelism::runs)
  Parallelism parallelism = Parallelism::runs;
  // The batch evaluator of Parallelism::batch: pagmo's default (for a PiTuningProblem, threads over
  // the cores through TBB). A user-defined bfe, e.g. one over processes, plugs in here.
  pagmo::bfe bfe{};
};

struct RunResult {
  std::uint64_t seed = 0;
  double kp = 0.0, ki = 0.0, cost = 0.0;
  unsigned long long evaluations = 0;
  std::vector<double> convergence;  // best cost after each evaluation
};

// Where a gain sits in the search box: on a bound means within 0.1 % of the range from it.
enum class Bound { interior, lower, upper };
Bound bound_of(double gain, const CampaignSettings& s);

struct CampaignResult {
  CampaignSettings settings;
  std::vector<RunResult> runs;
  RunResult best;
  bool best_on_bound = false;  // a gain of the best run lies on (within 0.1 % of the range from) a bound
  double mean = 0.0, std = 0.0, worst = 0.0;  // of the runs' final costs (std with N - 1)
};

// The algorithms of the comparison (Table 3's MPA and the peers), and a pagmo algorithm configured
// for the budget 2 N T. make_algorithm also knows pso_gen, pagmo's generational PSO (the PSO that
// takes a bfe), outside the comparison.
const std::vector<std::string>& algorithm_names();
pagmo::algorithm make_algorithm(const std::string& name, unsigned agents, unsigned iterations, unsigned seed);
// Whether the algorithm of that name evaluates its populations through a bfe (mpa, pso_gen: in
// Debian 12's pagmo 2.18 no other single-objective algorithm of the comparison has set_bfe).
bool takes_bfe(const std::string& name);
// Sets b on an algorithm that takes a bfe; false (and nothing set) for one that does not.
bool set_bfe(pagmo::algorithm& algo, const pagmo::bfe& b);

// cost must be thread-safe (the evaluators are).
CampaignResult run_campaign(const std::function<double(double, double)>& cost, const CampaignSettings& s);

}  // namespace microrov::tune
