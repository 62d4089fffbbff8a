// Speed of tuning: one cost evaluation and the paper's whole Table 3 campaign.
// Run: build/release/bench/tune_bench
#include <benchmark/benchmark.h>

#include "microrov/tune/campaign.hpp"
#include "microrov/tune/evaluator.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/paper_models.hpp"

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

// Table 3: heave [20, 400] and yaw [50, 300], 10 runs x 50 agents x 50 iterations each, MPA,
// runs in parallel on the cores available.
void BM_Table3Campaign(benchmark::State& state) {
  const tune::LinearEvaluator heave(vehicle::paper_heave(), tune::StepExperiment{});
  const tune::LinearEvaluator yaw(vehicle::paper_yaw(), tune::StepExperiment{});
  tune::CampaignSettings s;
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
BENCHMARK(BM_Table3Campaign)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
