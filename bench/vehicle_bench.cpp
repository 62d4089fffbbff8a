// Speed of the nonlinear vehicle. Run: build/release/bench/vehicle_bench
#include <benchmark/benchmark.h>

#include <thread>
#include <vector>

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

// The parameters of the fast path: the coarsest step that keeps the metrics (vehicle::fast_step).
VehicleParams fast_params() {
  VehicleParams p = default_params();
  p.internal_step_s = fast_step(p);
  return p;
}

// The default Scenario I (110 s) on the fast path, with sensors and the record.
void BM_ScenarioI_FastStep(benchmark::State& state) {
  const VehicleParams p = fast_params();
  const ClosedLoopOptions o = default_scenario(1);
  for (auto _ : state) {
    Simulator sim(p, 1);
    Record r = run_closed_loop(sim, p, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ScenarioI_FastStep)->Unit(benchmark::kMillisecond);

// An ensemble on the fast path: 1000 Scenario I runs over two threads, each run its own
// Simulator and seed.
void BM_ScenarioI_1000Runs_2Threads(benchmark::State& state) {
  const VehicleParams p = fast_params();
  const ClosedLoopOptions o = default_scenario(1);
  constexpr int runs = 1000, threads = 2;
  for (auto _ : state) {
    std::vector<std::thread> pool;
    for (int w = 0; w < threads; ++w)
      pool.emplace_back([&, w] {
        for (int i = w; i < runs; i += threads) {
          Simulator sim(p, static_cast<std::uint64_t>(i + 1));
          Record r = run_closed_loop(sim, p, o);
          benchmark::DoNotOptimize(r);
        }
      });
    for (std::thread& t : pool) t.join();
  }
}
BENCHMARK(BM_ScenarioI_1000Runs_2Threads)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
