#include "microrov/lti/rlocus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "microrov/lti/frequency_response.hpp"

namespace microrov::lti {

Roots closed_loop_poles(const TransferFunction& sys, double k) {
  if (!std::isfinite(k)) throw std::invalid_argument("rlocus: gain must be finite");
  Poly cl = polyadd(sys.den(), polyscale(sys.num(), k));
  return roots(cl);
}

namespace {

// Reorders cur so that cur[j] is the pole closest to prev[j] (greedy on the smallest distances).
void match(const Roots& prev, Roots& cur) {
  const std::size_t n = std::min(prev.size(), cur.size());
  Roots out(cur.size());
  std::vector<bool> used_prev(prev.size(), false), used_cur(cur.size(), false);
  for (std::size_t step = 0; step < n; ++step) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < prev.size(); ++i) {
      if (used_prev[i]) continue;
      for (std::size_t j = 0; j < cur.size(); ++j) {
        if (used_cur[j]) continue;
        const double d = std::abs(prev[i] - cur[j]);
        if (d < best) {
          best = d;
          bi = i;
          bj = j;
        }
      }
    }
    used_prev[bi] = used_cur[bj] = true;
    out[bi] = cur[bj];
  }
  // Branches that appear (improper loops) go after the matched ones.
  std::size_t slot = n;
  for (std::size_t j = 0; j < cur.size(); ++j)
    if (!used_cur[j] && slot < out.size()) out[slot++] = cur[j];
  cur = std::move(out);
}

}  // namespace

RootLocus rlocus(const TransferFunction& sys, std::vector<double> gains) {
  if (gains.empty()) {
    // Scale: the gain at which |k G| = 1 at the poles' typical magnitude.
    double scale = 1.0;
    {
      double m = 0.0;
      for (const Complex& p : poles(sys)) m = std::max(m, std::abs(p));
      const Complex x = sys.is_discrete() ? Complex(1.0, 0.0) : Complex(0.0, std::max(m, 1e-3));
      const double g = std::abs(sys(x));
      if (std::isfinite(g) && g > 0.0) scale = 1.0 / g;
    }
    gains.push_back(0.0);
    for (double k : logspace(std::log10(scale) - 3.0, std::log10(scale) + 3.0, 301)) gains.push_back(k);
  }
  for (double k : gains)
    if (!std::isfinite(k) || k < 0.0) throw std::invalid_argument("rlocus: gains must be finite and >= 0");
  std::sort(gains.begin(), gains.end());
  RootLocus r;
  r.gains = gains;
  for (double k : gains) {
    Roots p = closed_loop_poles(sys, k);
    if (!r.branches.empty()) match(r.branches.back(), p);
    r.branches.push_back(std::move(p));
  }
  return r;
}

}  // namespace microrov::lti
