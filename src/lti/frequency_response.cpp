#include "microrov/lti/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace microrov::lti {

std::vector<double> logspace(double lo, double hi, std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i)
    w[i] = std::pow(10.0, n == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1));
  return w;
}

std::vector<Complex> freqresp(const TransferFunction& sys, const std::vector<double>& w) {
  std::vector<Complex> h(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i]) || w[i] < 0.0) throw std::invalid_argument("freqresp: frequencies must be finite and >= 0");
    const Complex x = sys.is_discrete() ? std::polar(1.0, w[i] * sys.ts()) : Complex(0.0, w[i]);
    h[i] = sys(x);
  }
  return h;
}

Bode bode(const TransferFunction& sys, std::vector<double> w) {
  if (w.empty()) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    auto visit = [&](const Roots& r) {
      for (Complex x : r) {
        if (sys.is_discrete()) {
          if (std::abs(x) < 1e-12) continue;
          x = std::log(x) / sys.ts();
        }
        const double m = std::abs(x);
        if (m < 1e-9) continue;
        lo = std::min(lo, m);
        hi = std::max(hi, m);
      }
    };
    visit(poles(sys));
    visit(zeros(sys));
    if (!std::isfinite(lo)) lo = hi = 1.0;
    double top = std::log10(hi) + 2.0;
    if (sys.is_discrete()) top = std::min(top, std::log10(M_PI / sys.ts()));
    const double bottom = std::min(std::log10(lo) - 2.0, top - 1.0);
    w = logspace(bottom, top, static_cast<std::size_t>(std::ceil((top - bottom) * 50.0)) + 1);
  }
  Bode b;
  const std::vector<Complex> h = freqresp(sys, w);
  b.w = std::move(w);
  b.magnitude.resize(h.size());
  b.magnitude_db.resize(h.size());
  b.phase_deg.resize(h.size());
  double offset = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    b.magnitude[i] = std::abs(h[i]);
    b.magnitude_db[i] = 20.0 * std::log10(b.magnitude[i]);
    double ph = std::arg(h[i]) * 180.0 / M_PI + offset;
    if (i > 0) {
      while (ph - b.phase_deg[i - 1] > 180.0) {
        ph -= 360.0;
        offset -= 360.0;
      }
      while (ph - b.phase_deg[i - 1] < -180.0) {
        ph += 360.0;
        offset += 360.0;
      }
    }
    b.phase_deg[i] = ph;
  }
  return b;
}

}  // namespace microrov::lti
