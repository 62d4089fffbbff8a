#include "microrov/tune/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>
#include <thread>
#include <utility>

#include "microrov/tune/mpa.hpp"
#include "microrov/tune/problem.hpp"

namespace microrov::tune {

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names{"mpa", "pso", "gwo", "abc", "sa", "de", "sade", "cmaes"};
  return names;
}

pagmo::algorithm make_algorithm(const std::string& name, unsigned agents, unsigned iterations, unsigned seed) {
  if (agents < 8) throw std::invalid_argument("agents: at least 8 (DE, SADE and CMA-ES need them)");
  if (iterations < 1) throw std::invalid_argument("iterations: at least 1");
  // Budget: 2 N T evaluations, of which pagmo spends N on the initial population.
  const unsigned gens = 2 * iterations - 1;  // for algorithms that evaluate N per generation
  if (name == "mpa") return pagmo::algorithm{Mpa(iterations, seed)};
  if (name == "pso") return pagmo::algorithm{pagmo::pso(gens, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
  if (name == "pso_gen") return pagmo::algorithm{pagmo::pso_gen(gens, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
  if (name == "gwo") return pagmo::algorithm{pagmo::gwo(gens, seed)};
  // The artificial bee colony evaluates employed and onlooker bees: 2 N per generation.
  if (name == "abc") return pagmo::algorithm{pagmo::bee_colony(std::max(1u, iterations - 1), 20u, seed)};
  if (name == "de") return pagmo::algorithm{pagmo::de(gens, 0.8, 0.9, 2u, 0.0, 0.0, seed)};
  if (name == "sade") return pagmo::algorithm{pagmo::sade(gens, 2u, 1u, 0.0, 0.0, false, seed)};
  if (name == "cmaes") return pagmo::algorithm{pagmo::cmaes(gens, -1, -1, -1, -1, 0.5, 0.0, 0.0, false, true, seed)};
  if (name == "sa") {
    // Simulated annealing walks one point: n_T_adj * n_range_adj * bin_size * dim evaluations
    // (dim = 2); the temperature steps absorb the budget, within one step of it.
    const unsigned budget = 2 * agents * iterations - agents;
    const unsigned bin = 10u, n_range_adj = 1u;
    const unsigned n_t_adj = std::max(1u, (budget + bin) / (2u * bin * n_range_adj));
    return pagmo::algorithm{pagmo::simulated_annealing(10.0, 0.1, n_t_adj, n_range_adj, bin, 1.0, seed)};
  }
  throw std::invalid_argument("unknown algorithm '" + name + "' (use mpa, pso, gwo, abc, sa, de, sade, cmaes or pso_gen)");
}

bool takes_bfe(const std::string& name) { return name == "mpa" || name == "pso_gen"; }

bool set_bfe(pagmo::algorithm& algo, const pagmo::bfe& b) {
  if (Mpa* m = algo.extract<Mpa>()) {
    m->set_bfe(b);
    return true;
  }
  if (pagmo::pso_gen* p = algo.extract<pagmo::pso_gen>()) {
    p->set_bfe(b);
    return true;
  }
  return false;
}

namespace {

// One seeded run. With a bfe the initial population and every population the algorithm evaluates
// go out as batches; the batches record the convergence in order (ConvergenceBfe), so the run is
// the serial run bit for bit.
RunResult one_run(const std::function<double(double, double)>& cost, const CampaignSettings& s, std::uint64_t seed,
                  const pagmo::bfe* batch) {
  PiTuningProblem udp;
  udp.cost = cost;
  udp.kp_lo = udp.ki_lo = s.lo;
  udp.kp_hi = udp.ki_hi = s.hi;
  udp.convergence = std::make_shared<Convergence>();
  const auto s32 = static_cast<unsigned>(seed & 0xffffffffu);
  pagmo::algorithm algo = make_algorithm(s.algorithm, s.agents, s.iterations, s32);
  pagmo::population pop = batch ? pagmo::population{pagmo::problem{udp}, *batch, s.agents, s32}
                                : pagmo::population{pagmo::problem{udp}, s.agents, s32};
  if (batch) set_bfe(algo, *batch);
  pop = algo.evolve(pop);
  const pagmo::vector_double x = pop.champion_x();
  return {seed, x[0], x[1], pop.champion_f()[0], pop.get_problem().get_fevals(), udp.convergence->best_after_eval};
}

// The best run, whether it lies on a bound, and the statistics of the runs' final costs.
CampaignResult finish(CampaignResult r) {
  const CampaignSettings& s = r.settings;
  r.best = *std::min_element(r.runs.begin(), r.runs.end(), [](const RunResult& a, const RunResult& b) { return a.cost < b.cost; });
  r.best_on_bound = bound_of(r.best.kp, s) != Bound::interior || bound_of(r.best.ki, s) != Bound::interior;
  double sum = 0.0;
  r.worst = r.runs.front().cost;
  for (const RunResult& run : r.runs) {
    sum += run.cost;
    r.worst = std::max(r.worst, run.cost);
  }
  r.mean = sum / s.runs;
  double sq = 0.0;
  for (const RunResult& run : r.runs) sq += (run.cost - r.mean) * (run.cost - r.mean);
  r.std = s.runs > 1 ? std::sqrt(sq / (s.runs - 1)) : 0.0;
  return r;
}

}  // namespace

Bound bound_of(double gain, const CampaignSettings& s) {
  const double tol = 1e-3 * (s.hi - s.lo);
  if (std::abs(gain - s.hi) <= tol) return Bound::upper;
  if (std::abs(gain - s.lo) <= tol) return Bound::lower;
  return Bound::interior;
}

CampaignResult run_campaign(const std::function<double(double, double)>& cost, const CampaignSettings& s) {
  if (s.runs == 0) throw std::invalid_argument("runs: at least 1");
  if (!(s.lo < s.hi) || !std::isfinite(s.lo) || !std::isfinite(s.hi)) throw std::invalid_argument("bounds: need LO < HI");
  make_algorithm(s.algorithm, s.agents, s.iterations, 1);  // validate the name and sizes up front
  CampaignResult r;
  r.settings = s;
  r.runs.resize(s.runs);
  if (s.parallelism == Parallelism::batch && takes_bfe(s.algorithm)) {
    const pagmo::bfe batch{ConvergenceBfe{s.bfe}};
    for (unsigned i = 0; i < s.runs; ++i) r.runs[i] = one_run(cost, s, s.seed + i, &batch);
    return finish(std::move(r));
  }
  const unsigned threads = std::max(1u, std::min(s.runs, s.threads ? s.threads : std::thread::hardware_concurrency()));
  std::atomic<unsigned> next{0};
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < threads; ++w) {
    pool.emplace_back([&, w] {
      try {
        for (unsigned i = next++; i < s.runs; i = next++) r.runs[i] = one_run(cost, s, s.seed + i, nullptr);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  }
  for (std::thread& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return finish(std::move(r));
}

}  // namespace microrov::tune
