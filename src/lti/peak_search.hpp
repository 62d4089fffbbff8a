// Refinement of a local maximum of a function of one variable, bracketed by three points
// x0 < x1 < x2 with f(x1) >= f(x0), f(x2): successive parabolic steps (a smooth peak is found to
// round-off in a few evaluations), bisecting the larger half when a step leaves the bracket or
// stalls. The caller's f records the best value it sees; used on ln w by the peak-gain and mu
// frequency searches.
#pragma once

#include <algorithm>
#include <cmath>

namespace microrov::lti::detail {

template <typename F>
void refine_peak(F&& f, double x0, double x1, double x2, int max_steps) {
  double f0 = f(x0), f1 = f(x1), f2 = f(x2);
  if (f0 > f1 || f2 > f1) return;  // not a bracket: the caller's best stands
  for (int it = 0; it < max_steps && x2 - x0 > 1e-10 * std::max(1.0, std::abs(x1)); ++it) {
    const double num = (x1 - x0) * (x1 - x0) * (f1 - f2) - (x1 - x2) * (x1 - x2) * (f1 - f0);
    const double den = (x1 - x0) * (f1 - f2) - (x1 - x2) * (f1 - f0);
    double x = den != 0.0 ? x1 - 0.5 * num / den : x1;
    if (!(x > x0 && x < x2) || std::abs(x - x1) < 1e-12 * std::max(1.0, std::abs(x1)))
      x = x1 - x0 > x2 - x1 ? 0.5 * (x0 + x1) : 0.5 * (x1 + x2);
    const double fx = f(x);
    const bool flat = std::abs(fx - f1) <= 1e-14 * std::abs(f1);
    if (fx > f1) {
      if (x < x1) x2 = x1, f2 = f1;
      else x0 = x1, f0 = f1;
      x1 = x, f1 = fx;
    } else if (x < x1) {
      x0 = x, f0 = fx;
    } else {
      x2 = x, f2 = fx;
    }
    if (flat) break;
  }
}

}  // namespace microrov::lti::detail
