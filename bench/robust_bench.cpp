// Speed of the robustness analysis: SISO disk margins of the paper's loops, the H-infinity norm,
// and the vehicle's 2x2 loop (loop-at-a-time, multiloop and the sensitivity peaks).
// Run: build/release/bench/robust_bench; Octave's norm(sys, inf) beside it: bench/compare_octave_hinf.sh
#include <benchmark/benchmark.h>

#include "microrov/lti/lti.hpp"
#include "microrov/vehicle/coupled_loop.hpp"

namespace {

using namespace microrov;

// Arg: 0 heave MPA (eq 30, kp 400, ki 104), 1 yaw MPA (eq 29, kp 270, ki 68).
void BM_DiskMargin_PaperLoop(benchmark::State& state) {
  const lti::TransferFunction l = state.range(0) == 0 ? lti::pid(400.0, 104.0) * vehicle::paper_heave()
                                                      : lti::pid(270.0, 68.0) * vehicle::paper_yaw();
  for (auto _ : state) {
    lti::DiskMargin m = lti::diskmargin(l);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_DiskMargin_PaperLoop)->Arg(0)->Arg(1)->ArgName("loop")->Unit(benchmark::kMicrosecond);

// The H-infinity norm of the heave loop's sensitivity (3 states) and of the vehicle's 2x2 output
// sensitivity (9 states).
void BM_HinfNorm(benchmark::State& state) {
  const lti::StateSpace s =
      state.range(0) == 0
          ? lti::tf2ss(lti::feedback(lti::TransferFunction::gain(1.0), lti::pid(400.0, 104.0) * vehicle::paper_heave()))
          : lti::feedback_loop(vehicle::coupled_plant(vehicle::paper_coupled_models()),
                               vehicle::decentralised_pi(vehicle::paper_heave_mpa, vehicle::paper_yaw_mpa))
                .output_sensitivity;
  for (auto _ : state) {
    lti::PeakGain g = lti::hinfnorm(s);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_HinfNorm)->Arg(0)->Arg(1)->ArgName("model")->Unit(benchmark::kMicrosecond);

// Everything `microrov robust` computes for the vehicle: closed loop, loop-at-a-time and multiloop
// disk margins at the plant input and output, Ms, Mt and the KS peak.
void BM_VehicleRobustness(benchmark::State& state) {
  const lti::StateSpace p = vehicle::coupled_plant(vehicle::paper_coupled_models());
  const lti::StateSpace k = vehicle::decentralised_pi(vehicle::paper_heave_mpa, vehicle::paper_yaw_mpa, -0.3);
  for (auto _ : state) {
    lti::LoopRobustness r = lti::robustness(p, k);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_VehicleRobustness)->Unit(benchmark::kMicrosecond);

void BM_MultiloopDiskMargin(benchmark::State& state) {
  const lti::StateSpace s = lti::feedback_loop(vehicle::coupled_plant(vehicle::paper_coupled_models()),
                                               vehicle::decentralised_pi(vehicle::paper_heave_mpa, vehicle::paper_yaw_mpa))
                                .output_sensitivity;
  for (auto _ : state) {
    lti::MultiloopMargin m = lti::multiloop_disk_margin(s);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MultiloopDiskMargin)->Unit(benchmark::kMicrosecond);

}  // namespace
BENCHMARK_MAIN();
