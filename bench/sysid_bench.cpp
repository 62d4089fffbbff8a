// Speed of the sysid estimators on long records. Run: build/release/bench/sysid_bench
// `sysid_bench --write-data F.csv` writes the benchmark's data set and exits, so that another
// tool (bench/compare_octave_arx.sh) can estimate from exactly the same samples.
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "microrov/excitation/signals.hpp"
#include "microrov/lti/time_response.hpp"
#include "microrov/sysid/sysid.hpp"

namespace {

using namespace microrov;

// The paper's ARMAX(3,2,2,1) (eqs 25-27) driven by a random binary input, SNR 20 dB.
const sysid::IdData& armax_record(std::size_t n) {
  static std::size_t made = 0;
  static sysid::IdData d;
  if (made == n) return d;
  const lti::Poly a{1.0, -2.241, 1.552, -0.3099}, b{0.0, -3.201e-6, 6.678e-6}, c{1.0, -1.778, 0.8392};
  const std::vector<double> u = excitation::random_binary(100.0, 8, n, 1);
  std::mt19937_64 rng(1001);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> e(n);
  for (double& v : e) v = g(rng);
  std::vector<double> y = sysid::filter(b, a, u);
  const std::vector<double> w = sysid::filter(c, a, e);
  for (std::size_t k = 0; k < n; ++k) y[k] += 1.5e-3 * w[k];
  d = sysid::IdData(u, y, 0.05);
  made = n;
  return d;
}

void BM_Armax3221_1e5Samples(benchmark::State& state) {
  const sysid::IdData& d = armax_record(100000);
  for (auto _ : state) {
    sysid::PolyModel m = sysid::armax(d, sysid::ArmaxOrders(3, 2, 2, 1));
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * 100000);
}
BENCHMARK(BM_Armax3221_1e5Samples)->Unit(benchmark::kMillisecond);

void BM_Arx321_1e5Samples(benchmark::State& state) {
  const sysid::IdData& d = armax_record(100000);
  for (auto _ : state) {
    sysid::PolyModel m = sysid::arx(d, sysid::ArxOrders(3, 2, 1));
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * 100000);
}
BENCHMARK(BM_Arx321_1e5Samples)->Unit(benchmark::kMillisecond);

void BM_Iv4_321_1e5Samples(benchmark::State& state) {
  const sysid::IdData& d = armax_record(100000);
  for (auto _ : state) {
    sysid::PolyModel m = sysid::iv4(d, sysid::ArxOrders(3, 2, 1));
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_Iv4_321_1e5Samples)->Unit(benchmark::kMillisecond);

// tfest of eq 30 on a 120 s multistep record at 50 Hz, with SRIVC start and OE refinement.
void BM_Tfest_Eq30_6001Samples(benchmark::State& state) {
  excitation::MultistepOptions o;
  o.duration_s = 120.0;
  o.ts = 0.02;
  o.amplitude = 10.0;
  const std::vector<double> u = excitation::multistep(o);
  std::vector<double> t(u.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = 0.02 * static_cast<double>(k);
  const lti::TransferFunction g({0.001124, 0.0007853}, {1.0, 0.4956, 0.1273});
  const sysid::IdData d(u, lti::lsim(g, u, t).y, 0.02);
  for (auto _ : state) {
    sysid::IdTf m = sysid::tfest(d, 2, 1);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_Tfest_Eq30_6001Samples)->Unit(benchmark::kMillisecond);

void BM_Resid_1e5Samples(benchmark::State& state) {
  const sysid::IdData& d = armax_record(100000);
  const sysid::PolyModel m = sysid::armax(d, sysid::ArmaxOrders(3, 2, 2, 1));
  for (auto _ : state) {
    sysid::ResidResult r = sysid::resid(m, d);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Resid_1e5Samples)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--write-data") == 0) {
    sysid::write_csv(armax_record(100000), argv[2]);  // columns t, u, y
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
