// Campaigns: N seeded runs of one optimiser on one tuning problem, at an equal evaluation budget
// for every algorithm, with statistics and convergence curves; runs go in parallel.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <pagmo/algorithm.hpp>

namespace microrov::tune {

struct CampaignSettings {
  std::string algorithm = "mpa";  // mpa, pso, gwo, abc, sa, de, sade, cmaes
  unsigned agents = 50;           // population size N
  unsigned iterations = 50;       // MPA iterations T; the budget of every algorithm is 2 N T evaluations
  unsigned runs = 10;
  double lo = 20.0, hi = 400.0;   // the same bounds for kp and ki, as the paper's Table 3
  std::uint64_t seed = 1;         // run r uses seed + r
  unsigned threads = 0;           // 0: one per core
};

struct RunResult {
  std::uint64_t seed;
  double kp, ki, cost;
  unsigned long long evaluations;
  std::vector<double> convergence;  // best cost after each evaluation
};

struct CampaignResult {
  CampaignSettings settings;
  std::vector<RunResult> runs;
  RunResult best;
  bool best_on_bound;  // a gain of the best run lies on (within 0.1 % of the range from) a bound
  double mean, std, worst;  // of the runs' final costs (std with N - 1)
};

// The algorithms known by name, and a pagmo algorithm configured for the budget 2 N T.
const std::vector<std::string>& algorithm_names();
pagmo::algorithm make_algorithm(const std::string& name, unsigned agents, unsigned iterations, unsigned seed);

// cost must be thread-safe (the evaluators are).
CampaignResult run_campaign(const std::function<double(double, double)>& cost, const CampaignSettings& s);

}  // namespace microrov::tune
