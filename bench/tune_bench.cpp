// Speed of tuning: one cost evaluation and the paper's whole Table 3 campaign.
// Run: build/release/bench/tune_bench
#include <benchmark/benchmark.h>

#include "microrov/tune/campaign.hpp"
#include "microrov/tune/evaluator.hpp"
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
