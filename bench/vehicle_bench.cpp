// Speed of the nonlinear vehicle. Run: build/release/bench/vehicle_bench
#include <benchmark/benchmark.h>

#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace {

using namespace microrov::vehicle;

// Raw RK4 steps of the coupled model (four evaluations of the dynamics each).
void BM_Rk4Step(benchmark::State& state) {
  Simulator sim(default_params(), 1);
  sim.settle(1.0, std::nullopt);
  sim.set_commands(mix(120.0, 40.0));
  for (auto _ : state) {
    sim.step(1e-3);
    benchmark::DoNotOptimize(sim.state());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rk4Step);

// A whole 120 s Scenario I at the default 1 kHz internal step and 50 Hz control, with sensors and
// the telemetry record.
void BM_ScenarioI_120s(benchmark::State& state) {
  const VehicleParams& p = default_params();
  ClosedLoopOptions o = default_scenario(1);
  o.duration_s = 120.0;
  for (auto _ : state) {
    Simulator sim(p, 1);
    Record r = run_closed_loop(sim, p, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ScenarioI_120s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
