#include "microrov/lti/minreal.hpp"

#include <algorithm>
#include <cmath>

namespace microrov::lti {

TransferFunction minreal(const TransferFunction& sys, double tol) {
  Roots z = zeros(sys);
  Roots p = poles(sys);
  if (z.empty() || p.empty()) return sys;
  bool cancelled = false;
  for (std::size_t i = 0; i < z.size();) {
    auto best = p.end();
    double best_d = 0.0;
    for (auto it = p.begin(); it != p.end(); ++it) {
      const double d = std::abs(*it - z[i]);
      if (d <= tol * std::max(1.0, std::abs(*it)) && (best == p.end() || d < best_d)) {
        best = it;
        best_d = d;
      }
    }
    if (best != p.end()) {
      p.erase(best);
      z.erase(z.begin() + static_cast<std::ptrdiff_t>(i));
      cancelled = true;
    } else {
      ++i;
    }
  }
  if (!cancelled) return sys;
  const double gain = sys.num().front();  // denominator is monic
  return make_tf_trimmed(polyscale(poly(z), gain), poly(p), sys.ts());
}

}  // namespace microrov::lti
