// Excitation signals for identification experiments, each reproducible from its seed.
#pragma once

#include <cstdint>
#include <vector>

namespace microrov::excitation {

// Steps between levels held for random durations, as the paper's Fig 5: levels drawn from
// offset + amplitude * {-1, -0.5, 0, 0.5, 1} (levels_bipolar = false: {0, 0.25, 0.5, 0.75, 1}),
// never the same level twice in a row, each held for a duration uniform in [min_hold_s, max_hold_s].
struct MultistepOptions {
  double duration_s = 120.0;
  double ts = 0.02;
  double amplitude = 1.0;
  double offset = 0.0;
  double min_hold_s = 4.0;
  double max_hold_s = 15.0;
  bool levels_bipolar = true;
  double start_hold_s = 2.0;  // initial rest at the offset
  // > 0: every step falls on a multiple of this time (a whole number of samples), so that the
  // record can be down-sampled to it without moving a step between samples. 0: any sample.
  double step_grid_s = 0.0;
  std::uint64_t seed = 1;
};
std::vector<double> multistep(const MultistepOptions& opt);

// Maximal-length pseudo-random binary sequence of the given register order (2..20), values
// +/-amplitude, each bit held for hold_samples samples (MATLAB idinput 'prbs' with a band
// limit of 1/hold_samples); the register starts from a state drawn from the seed.
std::vector<double> prbs(int order, double amplitude, int hold_samples, std::size_t n, std::uint64_t seed);

// Random binary signal: +/-amplitude switching with probability 1/2 every hold_samples samples.
std::vector<double> random_binary(double amplitude, int hold_samples, std::size_t n, std::uint64_t seed);

}  // namespace microrov::excitation
