// Data simulated from known models for the sysid tests. Every random process takes a seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "microrov/excitation/signals.hpp"
#include "microrov/sysid/filter.hpp"
#include "microrov/sysid/id_data.hpp"

namespace microrov::sysid {
// The sysid tests excite their models with the project's own signals.
using excitation::multistep;
using excitation::prbs;
using excitation::MultistepOptions;
using excitation::random_binary;
}  // namespace microrov::sysid

namespace microrov::sysid::testing {

inline double variance(const std::vector<double>& x) {
  double m = 0.0, v = 0.0;
  for (double a : x) m += a;
  m /= static_cast<double>(x.size());
  for (double a : x) v += (a - m) * (a - m);
  return v / static_cast<double>(x.size());
}

inline std::vector<double> white(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> e(n);
  for (double& v : e) v = g(rng);
  return e;
}

// y = B/A u + sigma C/A e with e unit white noise; sigma is chosen so that the noise-free output
// has snr_db more power than the noise part. The input is a random binary signal held
// hold samples. Returns sigma (the innovation's standard deviation) through *sigma.
inline IdData armax_data(const Poly& a, const Poly& b, const Poly& c, std::size_t n, double snr_db, std::uint64_t seed,
                         double amplitude, int hold, double* sigma) {
  const std::vector<double> u = random_binary(amplitude, hold, n, seed);
  const std::vector<double> x = filter(b, a, u);
  const std::vector<double> v = filter(c, a, white(n, seed + 1000));
  const double s = std::sqrt(variance(x) / variance(v) / std::pow(10.0, snr_db / 10.0));
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) y[k] = x[k] + s * v[k];
  if (sigma) *sigma = s;
  return IdData(u, y, 0.05);
}

}  // namespace microrov::sysid::testing
