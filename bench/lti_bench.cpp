// Speed of the lti core on the paper's loops. Run: build/release/bench/lti_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "microrov/lti/lti.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace {

using namespace microrov;

// The full analysis a tuner runs per candidate: closed-loop poles, step_info, margins.
void BM_PiLoopAnalysis_Eq30(benchmark::State& state) {
  const lti::TransferFunction g = vehicle::paper_heave();
  const lti::TransferFunction c = lti::pid(400.0, 104.0);
  for (auto _ : state) {
    lti::LoopAnalysis a = lti::analyze_loop(g, c);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_PiLoopAnalysis_Eq30)->Unit(benchmark::kMicrosecond);

void BM_StepAndStepInfo_Eq30(benchmark::State& state) {
  const lti::TransferFunction t = lti::feedback(lti::pid(400.0, 104.0) * vehicle::paper_heave(), 1.0);
  for (auto _ : state) {
    lti::TimeResponse r = lti::step(t);
    lti::StepInfo s = lti::step_info(t);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_StepAndStepInfo_Eq30)->Unit(benchmark::kMicrosecond);

// step_info alone on the paper's closed loops: the MPA and MPRL PI loops on eqs 29 and 30 (third
// order), a P loop on eq 30 (second order) and the MPA heave loop with a 0.2 s thruster lag
// (fourth order). Arg: which loop.
lti::TransferFunction step_info_loop(int64_t which) {
  using vehicle::paper_heave;
  using vehicle::paper_yaw;
  switch (which) {
    case 0: return lti::feedback(lti::pid(400.0, 104.0) * paper_heave(), 1.0);
    case 1: return lti::feedback(lti::pid(550.0, 120.0) * paper_heave(), 1.0);
    case 2: return lti::feedback(lti::pid(270.0, 68.0) * paper_yaw(), 1.0);
    case 3: return lti::feedback(lti::pid(230.0, 90.0) * paper_yaw(), 1.0);
    case 4: return lti::feedback(lti::pid(400.0, 0.0) * paper_heave(), 1.0);
    default: return lti::feedback(lti::pid(400.0, 104.0) * paper_heave() * lti::TransferFunction({1.0}, {0.2, 1.0}), 1.0);
  }
}

void BM_StepInfo(benchmark::State& state) {
  const lti::TransferFunction t = step_info_loop(state.range(0));
  for (auto _ : state) {
    lti::StepInfo s = lti::step_info(t);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_StepInfo)->DenseRange(0, 5)->ArgName("loop")->Unit(benchmark::kMicrosecond);

void BM_Margin_Eq30(benchmark::State& state) {
  const lti::TransferFunction l = lti::pid(400.0, 104.0) * vehicle::paper_heave();
  for (auto _ : state) {
    lti::Margins m = lti::margin(l);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_Margin_Eq30)->Unit(benchmark::kMicrosecond);

void BM_Lsim_1e5Samples(benchmark::State& state) {
  const lti::TransferFunction g = vehicle::paper_coupled_tf();
  std::vector<double> t(100000), u(100000);
  for (std::size_t k = 0; k < t.size(); ++k) {
    t[k] = 0.01 * static_cast<double>(k);
    u[k] = std::sin(0.05 * t[k]) > 0 ? 1.0 : -1.0;  // a multistep-like square wave
  }
  for (auto _ : state) {
    lti::TimeResponse r = lti::lsim(g, u, t);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(t.size()));
}
BENCHMARK(BM_Lsim_1e5Samples)->Unit(benchmark::kMillisecond);

void BM_C2d_FourthOrder(benchmark::State& state) {
  // Heave and yaw in series: a fourth-order model.
  const lti::TransferFunction g = vehicle::paper_heave() * vehicle::paper_yaw();
  for (auto _ : state) {
    lti::TransferFunction d = lti::c2d(g, 0.02);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_C2d_FourthOrder)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
