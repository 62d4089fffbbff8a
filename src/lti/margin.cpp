#include "microrov/lti/margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace microrov::lti {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// p(s^2) with s^2 = -x: coefficient of x^k changes sign for odd k.
Poly substitute_minus(Poly p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if ((n - 1 - i) % 2 == 1) p[i] = -p[i];
  return p;
}

// Real roots of p inside [lo, hi], polished by Newton steps on p itself.
std::vector<double> real_roots_in(const Poly& p_in, double lo, double hi) {
  const Poly p = trim_leading(p_in);
  std::vector<double> out;
  if (p.size() < 2) return out;
  const Poly dp = polyder(p);
  for (const Complex& r : roots(p)) {
    if (std::abs(r.imag()) > 1e-6 * std::max(1.0, std::abs(r))) continue;
    double x = r.real();
    for (int it = 0; it < 3; ++it) {
      const double d = polyval(dp, x);
      if (d == 0.0) break;
      const double step = polyval(p, x) / d;
      if (!std::isfinite(step) || std::abs(step) > 1e-3 * std::max(1.0, std::abs(x))) break;
      x -= step;
    }
    const double slack = 1e-9 * std::max(1.0, std::abs(x));
    if (x >= lo - slack && x <= hi + slack) out.push_back(std::clamp(x, lo, hi));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
  }), out.end());
  return out;
}

double wrap180(double deg) {
  double r = std::fmod(deg + 180.0, 360.0);
  if (r <= 0.0) r += 360.0;
  return r - 180.0;
}

struct Candidates {
  std::vector<double> phase_cross_w;  // where Im L = 0
  std::vector<double> gain_cross_w;   // where |L| = 1
};

Candidates continuous_candidates(const TransferFunction& l) {
  Poly ne, no, de, dodd;
  even_odd_split(l.num(), ne, no);
  even_odd_split(l.den(), de, dodd);
  ne = substitute_minus(ne);
  no = substitute_minus(no);
  de = substitute_minus(de);
  dodd = substitute_minus(dodd);
  const Poly x{1.0, 0.0};
  // |N|^2 - |D|^2 with |P(jw)|^2 = pe(-x)^2 + x po(-x)^2, x = w^2.
  const Poly f = polyadd(polyadd(polymul(ne, ne), polymul(x, polymul(no, no))),
                         polyscale(polyadd(polymul(de, de), polymul(x, polymul(dodd, dodd))), -1.0));
  // Im(N conj D) / w = no de - ne do.
  const Poly q = polyadd(polymul(no, de), polyscale(polymul(ne, dodd), -1.0));
  Candidates c;
  for (double xr : real_roots_in(f, 0.0, inf))
    if (xr > 0.0) c.gain_cross_w.push_back(std::sqrt(xr));
  c.phase_cross_w.push_back(0.0);
  for (double xr : real_roots_in(q, 0.0, inf))
    if (xr > 0.0) c.phase_cross_w.push_back(std::sqrt(xr));
  return c;
}

// The bilinear map z = (1 + v T/2) / (1 - v T/2) takes the unit circle onto the imaginary axis,
// z = e^{j theta} <-> v = j (2/T) tan(theta/2), so the continuous method finds the crossings of the
// w-plane model exactly. This is far better conditioned than working in z when sampling is fast
// (poles crowd near z = 1), which is the usual case.
Poly to_w_plane(const Poly& p, std::size_t n, double ts) {
  const double h = ts / 2.0;
  Poly acc{0.0};
  const std::size_t d = p.size() - 1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t k = d - i;  // power of z
    Poly term{p[i]};
    for (std::size_t j = 0; j < k; ++j) term = polymul(term, {h, 1.0});
    for (std::size_t j = k; j < n; ++j) term = polymul(term, {-h, 1.0});
    acc = polyadd(acc, term);
  }
  return acc;
}

Candidates discrete_candidates(const TransferFunction& l) {
  const double ts = l.ts();
  const std::size_t n = std::max(l.num().size(), l.den().size()) - 1;
  const TransferFunction lw = make_tf_trimmed(to_w_plane(l.num(), n, ts), to_w_plane(l.den(), n, ts), 0.0);
  Candidates c = continuous_candidates(lw);
  auto back = [&](double nu) { return 2.0 * std::atan(nu * ts / 2.0) / ts; };
  for (double& w : c.gain_cross_w) w = back(w);
  for (double& w : c.phase_cross_w) w = back(w);
  c.phase_cross_w.push_back(M_PI / ts);  // z = -1 (v = infinity): L is real there
  return c;
}

}  // namespace

Margins margin(const TransferFunction& loop) {
  Margins m{inf, inf, std::nullopt, inf, std::nullopt, {}, {}, false};
  const bool discrete = loop.is_discrete();
  auto at = [&](double w) { return loop(discrete ? std::polar(1.0, w * loop.ts()) : Complex(0.0, w)); };
  const Candidates c = discrete ? discrete_candidates(loop) : continuous_candidates(loop);

  for (double w : c.phase_cross_w) {
    const Complex x = discrete ? std::polar(1.0, w * loop.ts()) : Complex(0.0, w);
    if (std::abs(polyval(loop.den(), x)) == 0.0) continue;  // a pole on the axis (integrator at w = 0)
    const Complex l = at(w);
    if (!std::isfinite(l.real()) || !(l.real() < 0.0)) continue;
    if (std::abs(l.imag()) > 1e-6 * std::abs(l)) continue;  // spurious root
    const double gain = 1.0 / std::abs(l);
    m.gain_margins.push_back({w, gain, 20.0 * std::log10(gain)});
  }
  for (double w : c.gain_cross_w) {
    const Complex l = at(w);
    if (!std::isfinite(l.real()) || std::abs(std::abs(l) - 1.0) > 1e-6) continue;
    m.phase_margins.push_back({w, wrap180(std::arg(l) * 180.0 / M_PI + 180.0)});
  }
  std::sort(m.gain_margins.begin(), m.gain_margins.end(), [](auto& a, auto& b) { return a.w < b.w; });
  std::sort(m.phase_margins.begin(), m.phase_margins.end(), [](auto& a, auto& b) { return a.w < b.w; });
  for (const GainMargin& g : m.gain_margins) {
    if (!m.wcg || std::abs(g.gain_db) < std::abs(m.gain_margin_db)) {
      m.gain_margin = g.gain;
      m.gain_margin_db = g.gain_db;
      m.wcg = g.w;
    }
  }
  for (const PhaseMargin& p : m.phase_margins) {
    if (!m.wcp || std::abs(p.phase_deg) < std::abs(m.phase_margin_deg)) {
      m.phase_margin_deg = p.phase_deg;
      m.wcp = p.w;
    }
  }
  // Characteristic polynomial of the unity-feedback loop: D + N.
  const Poly cl = polyadd(loop.den(), loop.num());
  m.closed_loop_stable = true;
  for (const Complex& p : roots(cl))
    if (discrete ? std::abs(p) >= 1.0 : p.real() >= 0.0) m.closed_loop_stable = false;
  if (trim_leading(cl).size() < loop.den().size()) m.closed_loop_stable = false;  // L(inf) = -1: improper loop
  return m;
}

}  // namespace microrov::lti
