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

double sign_of(const Poly& p, double x) {
  const double v = polyval(p, x);
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

// A root of p in [lo, hi], where p changes sign, by bisection to the last bit.
double bisect(const Poly& p, double lo, double hi) {
  const double slo = sign_of(p, lo);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    const double sm = sign_of(p, mid);
    if (sm == 0.0) return mid;
    if (sm == slo) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Positive real roots of p, polished by Newton steps on p itself. Every tolerance is relative to
// the root, so that a polynomial whose roots are all small (the w-plane image of a fast-sampled
// loop, in units of 2/Ts) is treated as its rescaled copy would be. A near-real pair (two close
// real roots, or a double one, split into a complex pair by round-off) is resolved by the signs of
// p across it.
std::vector<double> positive_real_roots(const Poly& p_in) {
  const Poly p = trim_leading(p_in);
  std::vector<double> out;
  if (p.size() < 2) return out;
  const Poly dp = polyder(p);
  for (const Complex& r : roots(p)) {
    const double mag = std::abs(r);
    if (!(r.real() > 0.0) || std::abs(r.imag()) > 1e-3 * mag) continue;
    if (std::abs(r.imag()) > 1e-9 * mag) {
      if (r.imag() < 0.0) continue;  // its conjugate brackets the same place
      const double lo = r.real() - 4.0 * r.imag(), hi = r.real() + 4.0 * r.imag(), mid = r.real();
      const double a = sign_of(p, lo), m = sign_of(p, mid), b = sign_of(p, hi);
      if (a * m < 0.0) out.push_back(bisect(p, lo, mid));
      if (m * b < 0.0) out.push_back(bisect(p, mid, hi));
      if (a * m >= 0.0 && m * b >= 0.0 && a * b < 0.0) out.push_back(bisect(p, lo, hi));
      continue;
    }
    double x = r.real();
    for (int it = 0; it < 3; ++it) {
      const double d = polyval(dp, x);
      if (d == 0.0) break;
      const double step = polyval(p, x) / d;
      if (!std::isfinite(step) || std::abs(step) > 1e-3 * std::abs(x)) break;
      x -= step;
    }
    if (x > 0.0) out.push_back(x);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(a); }),
            out.end());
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

// Crossing frequencies of a continuous model: |N|^2 - |D|^2 and Im N(jw) D(-jw) / w are polynomials
// in x = w^2.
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
  for (double xr : positive_real_roots(f)) c.gain_cross_w.push_back(std::sqrt(xr));
  c.phase_cross_w.push_back(0.0);
  for (double xr : positive_real_roots(q)) c.phase_cross_w.push_back(std::sqrt(xr));
  return c;
}

// Error-free transformations (Ogita, Rump and Oishi 2005): a + b = s + e and a b = p + e exactly.
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double z = s - a;
  e = (a - (s - z)) + (b - z);
}

// sum x_i y_i as accurate as if computed in twice the working precision, then rounded (Dot2).
double dot2(const std::vector<double>& x, const std::vector<double>& y) {
  double s = 0.0, c = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double p = x[i] * y[i];
    const double pe = std::fma(x[i], y[i], -p);
    double e = 0.0;
    two_sum(s, p, s, e);
    c += e + pe;
  }
  return s + c;
}

// p(z) (1 - u)^n with z = (1 + u) / (1 - u), a polynomial in u of degree n (descending): the
// bilinear map takes the unit circle z = e^{j theta} onto the imaginary axis u = j tan(theta / 2).
// A fast-sampled loop has its poles and zeros crowded near z = 1, where p's coefficients cancel:
// the u-plane coefficients are sums of p's coefficients times exact integers, formed with
// error-free products and sums, so the small ones (which carry the slow dynamics) are as accurate
// as the large ones. In the u-plane the loop is a continuous model with well-separated roots.
Poly to_u_plane(const Poly& p, std::size_t n) {
  // basis[m][k]: the coefficient of u^k in (1 + u)^m (1 - u)^(n - m), an integer.
  std::vector<Poly> basis(n + 1);
  for (std::size_t m = 0; m <= n; ++m) {
    Poly b{1.0};
    for (std::size_t j = 0; j < m; ++j) b = polymul(b, {1.0, 1.0});
    for (std::size_t j = m; j < n; ++j) b = polymul(b, {-1.0, 1.0});
    std::reverse(b.begin(), b.end());  // ascending
    basis[m] = b;
  }
  const std::size_t d = p.size() - 1;
  Poly out(n + 1);
  std::vector<double> coef(p.size()), weight(p.size());
  for (std::size_t k = 0; k <= n; ++k) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      coef[i] = p[i];
      weight[i] = basis[d - i][k];  // p[i] multiplies z^(d - i)
    }
    out[n - k] = dot2(coef, weight);
  }
  return out;
}

}  // namespace

Margins margin(const TransferFunction& loop) {
  Margins m{inf, inf, std::nullopt, inf, std::nullopt, {}, {}, false};
  const bool discrete = loop.is_discrete();
  const double ts = loop.ts();
  // A continuous model whose imaginary axis carries the loop's frequency response: the loop itself,
  // or the u-plane image of a discrete loop, L(e^{j w Ts}) = Lu(j tan(w Ts / 2)).
  const std::size_t n = std::max(loop.num().size(), loop.den().size()) - 1;
  const Poly nu = discrete ? to_u_plane(loop.num(), n) : loop.num();
  const Poly du = discrete ? to_u_plane(loop.den(), n) : loop.den();
  const TransferFunction lc = discrete ? make_tf_trimmed(nu, du, 0.0) : loop;
  auto rad_s = [&](double v) { return discrete ? 2.0 * std::atan(v) / ts : v; };
  const Candidates c = continuous_candidates(lc);

  auto add_gain_margin = [&](double w, Complex l) {
    if (!std::isfinite(l.real()) || !(l.real() < 0.0)) return;
    if (std::abs(l.imag()) > 1e-6 * std::abs(l)) return;  // spurious root
    const double gain = 1.0 / std::abs(l);
    m.gain_margins.push_back({w, gain, 20.0 * std::log10(gain)});
  };
  // An integrator: a pole at s = 0, or at z = 1 to within the round-off of D(1) = sum of D's
  // coefficients (c2d places it at 1 +- eps, where L(1) would be huge and of either sign).
  double den_abs_sum = 0.0;
  for (double d : loop.den()) den_abs_sum += std::abs(d);
  const bool integrator =
      discrete ? std::abs(du.back()) <= 16.0 * static_cast<double>(n + 1) * std::numeric_limits<double>::epsilon() * den_abs_sum
               : loop.den().back() == 0.0;
  for (double v : c.phase_cross_w) {
    if (v == 0.0 && integrator) continue;
    if (std::abs(polyval(lc.den(), Complex(0.0, v))) == 0.0) continue;  // a pole on the axis
    add_gain_margin(rad_s(v), lc(Complex(0.0, v)));
  }
  // z = -1 (the Nyquist frequency, u = infinity), where a discrete L is real.
  if (discrete && std::abs(polyval(loop.den(), Complex(-1.0, 0.0))) != 0.0) add_gain_margin(M_PI / ts, loop(Complex(-1.0, 0.0)));
  for (double v : c.gain_cross_w) {
    const Complex l = lc(Complex(0.0, v));
    if (!std::isfinite(l.real()) || std::abs(std::abs(l) - 1.0) > 1e-6) continue;
    m.phase_margins.push_back({rad_s(v), wrap180(std::arg(l) * 180.0 / M_PI + 180.0)});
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
  // Characteristic polynomial of the unity-feedback loop, D + N: its roots in the open left
  // half-plane (for a discrete loop, of the u-plane's, which are inside the unit circle; one at
  // u = infinity, z = -1, drops the degree).
  m.closed_loop_stable = true;
  if (trim_leading(polyadd(loop.den(), loop.num())).size() < loop.den().size()) m.closed_loop_stable = false;  // L(inf) = -1
  const Poly cl = trim_leading(polyadd(du, nu));
  if (discrete && cl.size() < n + 1) m.closed_loop_stable = false;
  for (const Complex& p : roots(cl))
    if (p.real() >= 0.0) m.closed_loop_stable = false;
  return m;
}

}  // namespace microrov::lti
