#include "microrov/excitation/signals.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace microrov::excitation {

std::vector<double> multistep(const MultistepOptions& o) {
  if (!(o.ts > 0.0) || !(o.duration_s > 0.0)) throw std::invalid_argument("multistep: duration and ts must be positive");
  if (!(o.min_hold_s > 0.0) || o.max_hold_s < o.min_hold_s)
    throw std::invalid_argument("multistep: need 0 < min_hold_s <= max_hold_s");
  if (o.step_grid_s < 0.0 || !std::isfinite(o.step_grid_s)) throw std::invalid_argument("multistep: step_grid_s must be >= 0");
  const double per_step = o.step_grid_s > 0.0 ? o.step_grid_s / o.ts : 1.0;
  const auto grid = static_cast<std::size_t>(std::llround(per_step));
  if (grid < 1 || std::abs(per_step - static_cast<double>(grid)) > 1e-6 * per_step)
    throw std::invalid_argument("multistep: step_grid_s must be a whole number of samples");
  // Durations in samples, rounded to the grid (at least one grid step).
  auto on_grid = [&](double seconds) {
    return grid * std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(seconds / o.ts / static_cast<double>(grid))));
  };
  const auto n = static_cast<std::size_t>(std::floor(o.duration_s / o.ts + 1e-9)) + 1;
  std::vector<double> u(n, o.offset);
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> hold(o.min_hold_s, o.max_hold_s);
  std::uniform_int_distribution<int> pick(0, 4);
  const double bipolar[] = {-1.0, -0.5, 0.0, 0.5, 1.0};
  const double unipolar[] = {0.0, 0.25, 0.5, 0.75, 1.0};
  const double* levels = o.levels_bipolar ? bipolar : unipolar;
  int last = o.levels_bipolar ? 2 : 0;  // the rest level
  std::size_t k = o.start_hold_s > 0.0 ? on_grid(o.start_hold_s) : 0;
  while (k < n) {
    int next;
    do next = pick(rng);
    while (next == last);
    last = next;
    const std::size_t len = on_grid(hold(rng));
    for (std::size_t i = k; i < std::min(n, k + len); ++i) u[i] = o.offset + o.amplitude * levels[next];
    k += len;
  }
  return u;
}

std::vector<double> prbs(int order, double amplitude, int hold_samples, std::size_t n, std::uint64_t seed) {
  // Feedback taps (1-based bit positions) of maximal-length Fibonacci LFSRs.
  static const int taps[][2] = {{0, 0},  {0, 0},  {2, 1},   {3, 2},   {4, 3},   {5, 3},   {6, 5},
                                {7, 6},  {8, 6},  {9, 5},   {10, 7},  {11, 9},  {12, 11}, {13, 12},
                                {14, 13}, {15, 14}, {16, 14}, {17, 14}, {18, 11}, {19, 18}, {20, 17}};
  if (order < 2 || order > 20) throw std::invalid_argument("prbs: order must be 2..20");
  if (hold_samples < 1) throw std::invalid_argument("prbs: hold_samples must be >= 1");
  const std::uint32_t mask = (1u << order) - 1u;
  std::uint32_t reg = static_cast<std::uint32_t>(std::mt19937_64(seed)() & mask);
  if (reg == 0) reg = 1;
  std::vector<double> u(n);
  // Taps of the recurrence a[k] = a[k-p] xor a[k-q] in the register's bit numbering.
  const int p = taps[order][0], q = taps[order][1];
  for (std::size_t k = 0; k < n; ++k) {
    if (k % static_cast<std::size_t>(hold_samples) == 0 && k > 0) {
      const std::uint32_t bit = ((reg >> (p - 1)) ^ (reg >> (q - 1))) & 1u;
      reg = ((reg << 1) | bit) & mask;
    }
    u[k] = (reg & 1u) ? amplitude : -amplitude;
  }
  return u;
}

std::vector<double> random_binary(double amplitude, int hold_samples, std::size_t n, std::uint64_t seed) {
  if (hold_samples < 1) throw std::invalid_argument("random_binary: hold_samples must be >= 1");
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution coin(0.5);
  std::vector<double> u(n);
  double v = coin(rng) ? amplitude : -amplitude;
  for (std::size_t k = 0; k < n; ++k) {
    if (k % static_cast<std::size_t>(hold_samples) == 0) v = coin(rng) ? amplitude : -amplitude;
    u[k] = v;
  }
  return u;
}

}  // namespace microrov::excitation
