// Speed of tuning: one cost evaluation, the paper's whole Table 3 campaign, and robust campaigns
// over an ensemble of linearised vehicles.
// Run: build/release/bench/tune_bench
#include <benchmark/benchmark.h>

#include "microrov/tune/campaign.hpp"
#include "microrov/tune/evaluator.hpp"
#include "microrov/tune/robust_cost.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/uncertainty.hpp"

namespace {

using namespace microrov;

// ITAE of the PI loop on eq 30, 30 s horizon at 100 Hz.
void BM_ItaeEvaluation_Eq30(benchmark::State& state) {
  const tune::LinearEvaluator ev(vehicle::paper_heave(), tune::StepExperiment{});
  double kp = 400.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev(kp, 104.0));
    kp = kp == 400.0 ? 399.0 : 400.0;
  }
}
BENCHMARK(BM_ItaeEvaluation_Eq30)->Unit(benchmark::kMicrosecond);

// The same ITAE on the nonlinear vehicle (heave step of 0.5 m at 1 m, paper MPA gains, yaw loop
// closed with its MPA gains): what `tune --evaluator nonlinear` pays per evaluation, at the fast
// step and, for reference, at the vehicle's 1 ms step.
void nonlinear_itae(benchmark::State& state, tune::NonlinearEvaluator::Integration integration) {
  const tune::NonlinearEvaluator ev(vehicle::default_params(), vehicle::Axis::heave, tune::StepExperiment{}, 0.5, 1.0,
                                    vehicle::paper_yaw_mpa, integration);
  double kp = 400.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev(kp, 104.0));
    kp = kp == 400.0 ? 399.0 : 400.0;
  }
}
void BM_NonlinearItaeEvaluation_Heave(benchmark::State& state) {
  nonlinear_itae(state, tune::NonlinearEvaluator::Integration::fast_step);
}
BENCHMARK(BM_NonlinearItaeEvaluation_Heave)->Unit(benchmark::kMicrosecond);
void BM_NonlinearItaeEvaluation_Heave_1ms(benchmark::State& state) {
  nonlinear_itae(state, tune::NonlinearEvaluator::Integration::configured_step);
}
BENCHMARK(BM_NonlinearItaeEvaluation_Heave_1ms)->Unit(benchmark::kMicrosecond);

// Table 3: heave [20, 400] and yaw [50, 300], 10 runs x 50 agents x 50 iterations each, MPA.
void table3_campaign(benchmark::State& state, tune::Parallelism parallelism) {
  const tune::LinearEvaluator heave(vehicle::paper_heave(), tune::StepExperiment{});
  const tune::LinearEvaluator yaw(vehicle::paper_yaw(), tune::StepExperiment{});
  tune::CampaignSettings s;
  s.parallelism = parallelism;
  for (auto _ : state) {
    s.lo = 20;
    s.hi = 400;
    tune::CampaignResult h = tune::run_campaign(std::cref(heave), s);
    s.lo = 50;
    s.hi = 300;
    tune::CampaignResult y = tune::run_campaign(std::cref(yaw), s);
    benchmark::DoNotOptimize(h);
    benchmark::DoNotOptimize(y);
  }
}

// The runs in parallel on the cores available.
void BM_Table3Campaign(benchmark::State& state) { table3_campaign(state, tune::Parallelism::runs); }
BENCHMARK(BM_Table3Campaign)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The runs in turn and each population a parallel batch: for a cost of 5 us a batch of 50 is too
// small to hide handing it to the threads (about a fifth slower; why cheap costs keep the runs in
// parallel).
void BM_Table3Campaign_Batch(benchmark::State& state) { table3_campaign(state, tune::Parallelism::batch); }
BENCHMARK(BM_Table3Campaign_Batch)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The heave loop's robust cost over `size` linearised vehicles of the built-in ensemble (seed 1).
tune::RobustCost heave_ensemble(std::size_t size, const tune::Aggregate& how) {
  const vehicle::VehicleParams nominal = vehicle::default_params();
  const tune::Ensemble e = tune::make_ensemble(nominal, vehicle::default_uncertainty(nominal), size, 1);
  return tune::RobustCost(tune::linear_plants(e.vehicles(), vehicle::Axis::heave, tune::StepExperiment{}), how);
}

// Building the ensemble: 32 sampled vehicles, each linearised and discretised.
void BM_RobustEnsemble32(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(heave_ensemble(32, {tune::Aggregate::Kind::cvar, 0.9}));
}
BENCHMARK(BM_RobustEnsemble32)->Unit(benchmark::kMillisecond)->Iterations(3);

// One robust cost: 32 evaluations and their CVaR.
void BM_RobustCostEvaluation32(benchmark::State& state) {
  const tune::RobustCost cost = heave_ensemble(32, {tune::Aggregate::Kind::cvar, 0.9});
  double kp = 300.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cost(kp, 104.0));
    kp = kp == 300.0 ? 299.0 : 300.0;
  }
}
BENCHMARK(BM_RobustCostEvaluation32)->Unit(benchmark::kMicrosecond);

// The robust campaign of the issue: MPA, 50 agents x 50 iterations, ensemble of 32, linear
// evaluator, CVaR at 0.9; the runs in parallel (each evaluating serially, batch:0) against the
// runs in turn (each population a parallel batch, batch:1), the choice docs/robust-tuning.md
// explains. Target for one run: 10 s on a 2-core machine.
void robust_campaign(benchmark::State& state, unsigned runs) {
  const tune::RobustCost cost = heave_ensemble(32, {tune::Aggregate::Kind::cvar, 0.9});
  tune::CampaignSettings s;
  s.runs = runs;
  s.lo = 20;
  s.hi = 400;
  s.parallelism = state.range(0) ? tune::Parallelism::batch : tune::Parallelism::runs;
  for (auto _ : state) benchmark::DoNotOptimize(tune::run_campaign(cost, s));
}
void BM_RobustCampaign_1Run(benchmark::State& state) { robust_campaign(state, 1); }
BENCHMARK(BM_RobustCampaign_1Run)->ArgName("batch")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
void BM_RobustCampaign_4Runs(benchmark::State& state) { robust_campaign(state, 4); }
BENCHMARK(BM_RobustCampaign_4Runs)->ArgName("batch")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
