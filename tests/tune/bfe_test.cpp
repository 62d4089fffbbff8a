// Batch fitness evaluation: MPA and the campaign through a pagmo bfe give the serial results bit
// for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/thread_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include "microrov/tune/campaign.hpp"
#include "microrov/tune/evaluator.hpp"
#include "microrov/tune/mpa.hpp"
#include "microrov/tune/problem.hpp"
#include "microrov/tune/robust_cost.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/uncertainty.hpp"

namespace microrov::tune {
namespace {

using pagmo::vector_double;

bool same_bits(const vector_double& a, const vector_double& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Rastrigin in 10 dimensions: pure, so safe to evaluate from several threads on one object.
struct Rastrigin {
  vector_double fitness(const vector_double& x) const {
    double f = 0.0;
    for (double v : x) f += v * v - 10 * std::cos(2 * M_PI * v) + 10;
    return {f};
  }
  std::pair<vector_double, vector_double> get_bounds() const { return {vector_double(10, -5.12), vector_double(10, 5.12)}; }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
};

void expect_same_populations(const pagmo::population& a, const pagmo::population& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same_bits(a.get_x()[i], b.get_x()[i])) << "agent " << i;
    EXPECT_TRUE(same_bits(a.get_f()[i], b.get_f()[i])) << "agent " << i;
  }
  EXPECT_TRUE(same_bits(a.champion_x(), b.champion_x()));
  EXPECT_TRUE(same_bits(a.champion_f(), b.champion_f()));
  EXPECT_EQ(a.get_problem().get_fevals(), b.get_problem().get_fevals());
}

TEST(Bfe, MpaThroughABatchEvaluatorEqualsTheSerialPathBitForBit) {
  const pagmo::problem prob{Rastrigin{}};
  // T = 60 crosses all three phases and draws both FADs branches.
  for (unsigned seed : {1u, 7u, 12345u}) {
    pagmo::population serial{prob, 24u, seed};
    pagmo::population batched{prob, pagmo::bfe{pagmo::thread_bfe{}}, 24u, seed};
    expect_same_populations(serial, batched);
    Mpa plain(60, seed), with_bfe(60, seed);
    with_bfe.set_bfe(pagmo::bfe{pagmo::thread_bfe{}});
    EXPECT_FALSE(plain.has_bfe());
    EXPECT_TRUE(with_bfe.has_bfe());
    pagmo::algorithm a{plain}, b{with_bfe};
    serial = a.evolve(serial);
    batched = b.evolve(batched);
    expect_same_populations(serial, batched);
    EXPECT_EQ(serial.get_problem().get_fevals(), 2u * 24u * 60u);
    EXPECT_EQ(a.extract<Mpa>()->get_log(), b.extract<Mpa>()->get_log());
    // pagmo's default bfe picks threads for this problem, with the same result.
    Mpa with_default(60, seed);
    with_default.set_bfe(pagmo::bfe{});
    pagmo::population again{prob, pagmo::bfe{}, 24u, seed};
    again = pagmo::algorithm{with_default}.evolve(again);
    expect_same_populations(serial, again);
  }
}

TEST(Bfe, TheTuningProblemDeclaresItselfSafeForConcurrentCalls) {
  PiTuningProblem udp;
  udp.cost = [](double kp, double ki) { return kp + ki; };
  EXPECT_EQ(pagmo::problem{udp}.get_thread_safety(), pagmo::thread_safety::constant);
  EXPECT_TRUE(takes_bfe("mpa"));
  EXPECT_TRUE(takes_bfe("pso_gen"));
  for (const char* name : {"pso", "gwo", "abc", "sa", "de", "sade", "cmaes"}) {
    EXPECT_FALSE(takes_bfe(name)) << name;
    pagmo::algorithm algo = make_algorithm(name, 10, 5, 1);
    EXPECT_FALSE(set_bfe(algo, pagmo::bfe{})) << name;
  }
  pagmo::algorithm mpa = make_algorithm("mpa", 10, 5, 1);
  EXPECT_TRUE(set_bfe(mpa, pagmo::bfe{}));
  EXPECT_TRUE(mpa.extract<Mpa>()->has_bfe());
}

// The campaign both ways: runs in parallel with serial evaluation, or runs in turn with the
// populations in parallel batches. Every run's gains, cost, evaluation count and convergence
// curve agree bit for bit.
void expect_same_campaigns(const CampaignResult& a, const CampaignResult& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].seed, b.runs[i].seed);
    EXPECT_TRUE(same_bits({a.runs[i].kp, a.runs[i].ki, a.runs[i].cost}, {b.runs[i].kp, b.runs[i].ki, b.runs[i].cost})) << "run " << i;
    EXPECT_EQ(a.runs[i].evaluations, b.runs[i].evaluations);
    EXPECT_TRUE(same_bits(a.runs[i].convergence, b.runs[i].convergence)) << "run " << i;
  }
  EXPECT_EQ(a.best.seed, b.best.seed);
}

TEST(Bfe, BatchCampaignEqualsTheParallelRunsCampaign) {
  const vehicle::VehicleParams nominal = vehicle::default_params();
  const Ensemble ens = make_ensemble(nominal, vehicle::default_uncertainty(nominal), 8, 2);
  const RobustCost cost(linear_plants(ens.vehicles(), vehicle::Axis::heave, StepExperiment{}), {Aggregate::Kind::cvar, 0.75});
  for (const char* algorithm : {"mpa", "pso_gen", "gwo"}) {
    CampaignSettings s;
    s.algorithm = algorithm;
    s.agents = 12;
    s.iterations = 8;
    s.runs = 3;
    s.seed = 21;
    const CampaignResult runs = run_campaign(cost, s);
    s.parallelism = Parallelism::batch;
    const CampaignResult batch = run_campaign(cost, s);
    s.bfe = pagmo::bfe{pagmo::thread_bfe{}};
    const CampaignResult threads = run_campaign(cost, s);
    SCOPED_TRACE(algorithm);
    expect_same_campaigns(runs, batch);
    expect_same_campaigns(runs, threads);
    EXPECT_EQ(runs.runs[0].evaluations, 2ull * 12 * 8);
    EXPECT_EQ(runs.runs[0].convergence.size(), runs.runs[0].evaluations);
  }
}

TEST(Bfe, ConvergenceIsRecordedInBatchOrder) {
  PiTuningProblem udp;
  udp.cost = [](double kp, double ki) { return kp * ki; };
  udp.kp_hi = udp.ki_hi = 10.0;
  udp.convergence = std::make_shared<Convergence>();
  const pagmo::problem p{udp};
  const pagmo::bfe b{ConvergenceBfe{pagmo::bfe{pagmo::thread_bfe{}}}};
  const vector_double f = b(p, {3, 3, 1, 2, 2, 2, 0.5, 1});
  EXPECT_EQ(f, (vector_double{9, 2, 4, 0.5}));
  EXPECT_EQ(udp.convergence->best_after_eval, (std::vector<double>{9, 2, 2, 0.5}));
  EXPECT_EQ(p.get_fevals(), 4u);
}

}  // namespace
}  // namespace microrov::tune
