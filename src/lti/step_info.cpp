#include "microrov/lti/step_info.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/KroneckerProduct>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace microrov::lti {

const char* to_string(StepInfo::Status s) {
  switch (s) {
    case StepInfo::Status::ok: return "ok";
    case StepInfo::Status::unstable: return "unstable";
    case StepInfo::Status::not_settled: return "not_settled";
    case StepInfo::Status::no_change: return "no_change";
  }
  return "?";
}

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double eps = std::numeric_limits<double>::epsilon();

void check_options(const StepInfoOptions& opt) {
  if (!(opt.settling_threshold > 0.0 && opt.settling_threshold < 1.0))
    throw std::invalid_argument("step_info: settling threshold must be in (0, 1)");
  if (!(opt.rise_low >= 0.0 && opt.rise_low < opt.rise_high && opt.rise_high <= 1.0))
    throw std::invalid_argument("step_info: rise limits must satisfy 0 <= low < high <= 1");
}

// Root of f on [a, b] (f(a), f(b) of opposite signs or zero) by Newton steps safeguarded by
// bisection. f(x, value, derivative).
template <class F>
double solve_bracketed(const F& f, double a, double b) {
  double fa, dfa, fb, dfb;
  f(a, fa, dfa);
  f(b, fb, dfb);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  if ((fa < 0) == (fb < 0)) return std::abs(fa) < std::abs(fb) ? a : b;  // no sign change (round-off)
  double x = a - fa * (b - a) / (fb - fa);  // secant start
  for (int it = 0; it < 100; ++it) {
    double fx, dfx;
    f(x, fx, dfx);
    if (fx == 0.0) return x;
    if ((fx < 0) == (fa < 0)) {
      a = x;
      fa = fx;
    } else {
      b = x;
    }
    double next = dfx != 0.0 ? x - fx / dfx : 0.5 * (a + b);
    if (!(next > std::min(a, b) && next < std::max(a, b))) next = 0.5 * (a + b);
    if (std::abs(next - x) <= 2.0 * eps * std::abs(x) || std::abs(b - a) <= 2.0 * eps * std::abs(x)) return next;
    x = next;
  }
  return x;
}

// ---------------------------------------------------------------------------------------------
// Continuous models: the closed form of the step response,
//   y(t) = y_final + sum_m Re( e^{c_m t} P_m(t) ),  t > 0,
// the inverse Laplace transform of F(s) = G(s)/s (strictly proper, so no impulse): the pole at 0
// gives y_final = G(0); every other pole or cluster of poles gives one term. A simple pole has a
// constant P (its residue); a cluster of (nearly) repeated poles with centre c has the Taylor
// series P(t) = sum_k M_k t^k / k! with M_k = (1 / 2 pi i) closed integral F(s) (s - c)^k ds on a
// circle around the cluster, computed by the trapezoidal rule (exponentially accurate for an
// analytic integrand). A repeated pole gives the t^k e^{ct} terms exactly, a near-repeated one
// without the cancelling huge residues of its partial fractions. A conjugate pair is kept once,
// doubled.
struct Mode {
  Complex c;
  std::array<std::vector<Complex>, 3> q;  // d^j/dt^j (e^{ct} P(t)) = e^{ct} Q_j(t); Q_0 = P
  std::vector<double> mag;                // |coefficients of P|: the envelope e^{Re c t} sum |p_k| t^k
  double life = 0.0;                      // the envelope is below its share of the tolerance after this
  double cap = 0.0;                       // grid step that resolves the mode while it lives
};

struct ClosedForm {
  double y_final = 0.0;
  double y0 = 0.0;       // y(0+): the feed-through
  double lead = 0.0;      // leading numerator coefficient: y^(r)(0+) for relative degree r
  int rel_degree = 0;
  std::vector<Mode> modes;
  double zero_scale = 0.0;  // the largest |pole| or |zero| bound: the fastest time scale
  double noise = 0.0;       // round-off level of y

  // y^(j)(t), j = 0..nd (nd <= 2).
  void eval(double t, int nd, double* out) const {
    out[0] = y_final;
    for (int j = 1; j <= nd; ++j) out[j] = 0.0;
    for (const Mode& m : modes) {
      const double e = std::exp(m.c.real() * t);
      double er = e, ei = 0.0;
      if (m.c.imag() != 0.0) {
        er = e * std::cos(m.c.imag() * t);
        ei = e * std::sin(m.c.imag() * t);
      }
      for (int j = 0; j <= nd; ++j) {
        const std::vector<Complex>& q = m.q[static_cast<std::size_t>(j)];
        double pr = q.back().real(), pi = q.back().imag();
        for (std::size_t k = q.size() - 1; k-- > 0;) {
          pr = pr * t + q[k].real();
          pi = pi * t + q[k].imag();
        }
        out[j] += er * pr - ei * pi;
      }
    }
  }

  // Bound on |y(t) - y_final|; decreasing for t >= t_decreasing().
  double envelope(double t) const {
    double s = 0.0;
    for (const Mode& m : modes) s += mode_envelope(m, t);
    return s;
  }
  static double mode_envelope(const Mode& m, double t) {
    double p = 0.0;
    for (std::size_t k = m.mag.size(); k-- > 0;) p = p * t + m.mag[k];
    return std::exp(m.c.real() * t) * p;
  }
  double t_decreasing() const {
    double t = 0.0;
    for (const Mode& m : modes) t = std::max(t, static_cast<double>(m.mag.size() - 1) / -m.c.real());
    return t;
  }
};

Complex horner(const Poly& p, Complex x) {
  Complex v = 0.0;
  for (double c : p) v = v * x + c;
  return v;
}

// The mode with P's coefficients a: the derivatives' polynomials, the envelope's coefficients and
// the grid step that resolves it (16 steps a period when it oscillates).
void finish_mode(Mode& m, std::vector<Complex> a) {
  m.q[0] = std::move(a);
  m.mag.clear();
  for (const Complex& x : m.q[0]) m.mag.push_back(std::abs(x));
  for (std::size_t j = 1; j < 3; ++j) {
    const std::vector<Complex>& prev = m.q[j - 1];
    std::vector<Complex> next(prev.size());
    for (std::size_t k = 0; k < prev.size(); ++k) {
      next[k] = m.c * prev[k];
      if (k + 1 < prev.size()) next[k] += static_cast<double>(k + 1) * prev[k + 1];
    }
    m.q[j] = std::move(next);
  }
  const double w = std::abs(m.c);
  m.cap = (m.c.imag() != 0.0 ? 0.4 : (m.q[0].size() > 1 ? 0.5 : 1.0)) / w;
}

// The closed form of a stable continuous model's step response (poles p of G, none at 0).
ClosedForm make_closed_form(const TransferFunction& sys, const Roots& p) {
  ClosedForm cf;
  const Poly& num = sys.num();
  const Poly& den = sys.den();  // monic
  cf.y_final = dcgain(sys);
  cf.rel_degree = sys.relative_degree();
  cf.y0 = cf.rel_degree == 0 ? num.front() : 0.0;
  cf.lead = num.front();
  const std::size_t n = p.size();
  double pmax = 0.0;
  for (const Complex& x : p) pmax = std::max(pmax, std::abs(x));
  // Fujiwara's bound on the zeros' magnitudes: no root factorisation needed.
  double zmax = 0.0;
  for (std::size_t i = 1; i < num.size(); ++i)
    zmax = std::max(zmax, std::pow(std::abs(num[i] / num.front()), 1.0 / static_cast<double>(i)));
  cf.zero_scale = std::max(pmax, 2.0 * zmax);

  // Single-linkage clusters of poles closer than 1 % of their magnitude (a computed m-fold root
  // spreads by about eps^(1/m): 1e-8 for a double, 1e-5 for a triple, 2e-4 for a quadruple,
  // 1e-3 for a quintuple, 9e-3 for a sevenfold root).
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (std::abs(p[i] - p[j]) <= 1e-2 * std::max(std::abs(p[i]), std::abs(p[j]))) parent[find(i)] = find(j);

  const Poly dden = polyder(den);
  auto add_simple = [&](const Complex& pi) {
    if (pi.imag() < 0.0) return;  // the upper member of the pair stands for both
    Complex r = horner(num, pi) / (pi * horner(dden, pi));
    Mode m;
    m.c = pi;
    if (pi.imag() > 0.0) r *= 2.0;
    else r = r.real();
    finish_mode(m, {r});
    cf.modes.push_back(std::move(m));
  };
  auto F = [&](Complex s) { return horner(num, s) / (s * horner(den, s)); };

  std::vector<bool> done(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (done[i]) continue;
    std::vector<std::size_t> members;
    for (std::size_t j = 0; j < n; ++j)
      if (find(j) == find(i)) members.push_back(j);
    for (std::size_t j : members) done[j] = true;
    if (members.size() == 1) {
      add_simple(p[i]);
      continue;
    }
    double im_lo = inf, im_hi = -inf;
    Complex c = 0.0;
    for (std::size_t j : members) {
      im_lo = std::min(im_lo, p[j].imag());
      im_hi = std::max(im_hi, p[j].imag());
      c += p[j];
    }
    c /= static_cast<double>(members.size());
    const bool self_conjugate = im_lo <= 0.0 && im_hi >= 0.0;
    if (!self_conjugate && im_hi < 0.0) continue;  // the mirror of an upper cluster
    if (self_conjugate) c = c.real();
    double radius = 0.0, dist = std::abs(c);  // s = 0 is a pole of F too
    for (std::size_t j = 0; j < n; ++j) {
      const double d = std::abs(p[j] - c);
      if (find(j) == find(i)) radius = std::max(radius, d);
      else dist = std::min(dist, d);
    }
    // The circle: at least twice the cluster's radius and at most half the distance to the other
    // poles (with 128 points the trapezoidal rule's error for the first 60 coefficients is then
    // below 2^-68); preferably half the decay rate: as large as that, the round-off of F near
    // an m-fold pole (about eps (|c| / rho)^m relative) stays small, and no larger, the
    // round-off of the Taylor coefficients (eps |F| rho^{k+1} / k!, summing to eps |F| rho
    // e^{rho t}) still decays with the mode. Partial fractions of poles this close would be
    // garbage (their residues come from G'(p) at a near-double root), so the cluster is only
    // split up if it cannot be circled at all.
    const double rho = std::min(dist / 2.0, std::max(2.0 * radius, -0.5 * c.real()));
    if (rho < 2.0 * radius) {
      for (std::size_t j : members) add_simple(p[j]);
      continue;
    }
    constexpr int N = 128, K_max = 60;
    std::vector<Complex> a(K_max + 1, 0.0);
    for (int k = 0; k < N; ++k) {
      const double th = 2.0 * M_PI * k / N;
      const Complex u = rho * Complex(std::cos(th), std::sin(th));
      Complex v = F(c + u) * u / static_cast<double>(N);  // (s - c)^{k+1} / N, k = 0
      for (int j = 0; j <= K_max; ++j) {
        a[static_cast<std::size_t>(j)] += v;
        v *= u / static_cast<double>(j + 1);
      }
    }
    // Truncation: past the multiplicity the true coefficients shrink like radius^k / k! (they
    // vanish for an exactly repeated pole); keep them while (radius t)^k / k! matters up to 40
    // time constants of the mode, beyond its life.
    const double rt = radius * 40.0 / -c.real();
    std::size_t keep = members.size();
    for (double term = 1.0; keep < static_cast<std::size_t>(K_max) + 1 && term > 1e-17; ++keep)
      term *= rt / static_cast<double>(keep - members.size() + 1);
    a.resize(keep);
    for (Complex& x : a) x = self_conjugate ? Complex(x.real(), 0.0) : 2.0 * x;
    Mode m;
    m.c = c;
    finish_mode(m, std::move(a));
    cf.modes.push_back(std::move(m));
  }
  // Round-off level of y: that of the sum, or what the closed form makes of y(0+), known
  // exactly, if worse (the residues carry the error of the computed poles).
  double amp = std::abs(cf.y_final);
  for (const Mode& m : cf.modes) amp += m.mag.front();
  double v[1];
  cf.eval(0.0, 0, v);
  cf.noise = std::max(64.0 * eps * amp, 8.0 * std::abs(v[0] - cf.y0));
  return cf;
}

// Each mode's life: after it, its envelope stays below budget (found past the envelope's maximum,
// where it decreases).
void set_lives(ClosedForm& cf, double tol) {
  const double budget = tol / static_cast<double>(std::max<std::size_t>(1, cf.modes.size()));
  for (Mode& m : cf.modes) {
    const double sigma = -m.c.real();
    if (m.mag.size() == 1) {
      m.life = m.mag[0] > budget ? std::log(m.mag[0] / budget) / sigma : 0.0;
      continue;
    }
    double lo = static_cast<double>(m.mag.size() - 1) / sigma;
    if (ClosedForm::mode_envelope(m, lo) <= budget) {
      m.life = lo;
      continue;
    }
    double hi = lo + 1.0 / sigma;
    while (ClosedForm::mode_envelope(m, hi) > budget) hi = lo + 2.0 * (hi - lo);
    for (int it = 0; it < 60 && hi - lo > 1e-6 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (ClosedForm::mode_envelope(m, mid) > budget ? lo : hi) = mid;
    }
    m.life = hi;
  }
}

struct Node {
  double t, y, d1, d2;
};
struct Point {  // a node or an extremum; y is monotone between consecutive points
  double t, y;
};

// The response as monotone pieces over [0, t_end], found on a grid that resolves every living
// mode and the fastest zero, with each extremum solved on the closed form.
class ExactStep {
 public:
  ExactStep(ClosedForm cf, const StepInfoOptions& opt) : cf_(std::move(cf)), opt_(opt) {}

  StepInfo run() {
    StepInfo info;
    info.steady_state = cf_.y_final;
    const double yf = cf_.y_final;
    const double dir = yf > 0 ? 1.0 : -1.0;
    const double lo = opt_.rise_low * yf, hi = opt_.rise_high * yf;
    const double scale = std::max(std::abs(yf), std::abs(cf_.y0 - yf));
    double tol = 1e-12 * scale;
    for (int attempt = 0; attempt < 4; ++attempt) {
      set_lives(cf_, tol);
      horizon_ = 0.0;
      for (const Mode& m : cf_.modes) horizon_ = std::max(horizon_, m.life);
      horizon_ = std::max(horizon_, cf_.t_decreasing());
      const bool early = build(dir, hi);
      characterise(info, dir, lo, hi);
      // Stopped early, the envelope proved that nothing later matters; at the horizon it is below
      // the tolerance, which must also be far below the band (it is unless the band is far below
      // the response's scale: then certify a longer tail).
      const double band = opt_.settling_threshold * e_peak_;
      if (early || cf_.envelope(points_.back().t) <= 1e-3 * band || attempt == 3) break;
      tol = 1e-6 * band;
    }
    return info;
  }

 private:
  Node node(double t) const {
    double v[3];
    cf_.eval(t, 2, v);
    return {t, v[0], v[1], v[2]};
  }
  double sgn_d1(std::size_t k) const {
    if (k == 0 && cf_.rel_degree >= 1) return cf_.lead > 0 ? 1.0 : -1.0;
    return nodes_[k].d1 > 0 ? 1.0 : (nodes_[k].d1 < 0 ? -1.0 : 0.0);
  }

  double solve_extremum(double a, double b) const {
    return solve_bracketed([&](double x, double& f, double& df) {
      double v[3];
      cf_.eval(x, 2, v);
      f = v[1];
      df = v[2];
    }, a, b);
  }
  double solve_level(double a, double b, double level) const {
    return solve_bracketed([&](double x, double& f, double& df) {
      double v[2];
      cf_.eval(x, 1, v);
      f = v[0] - level;
      df = v[1];
    }, a, b);
  }

  // Can y' (of one sign at both ends) reach zero inside [a, b]? The cubic Hermite model of y'
  // from its values and slopes at the ends is accurate to a small fraction at this resolution;
  // a dip to a quarter of the smaller end value is refined by subdivision.
  static bool may_dip(const Node& a, const Node& b, double s) {
    const double h = b.t - a.t;
    const double f0 = s * a.d1, f1 = s * b.d1, m0 = s * a.d2 * h, m1 = s * b.d2 * h;
    const double thr = 0.25 * std::min(f0, f1);
    if (m0 >= 0.0 && m1 <= 0.0) return false;  // rising then falling: the ends are the minima
    // H(u) = h00 f0 + h10 m0 + h01 f1 + h11 m1 on [0, 1]; check its critical points.
    const double A = 6 * f0 + 3 * m0 - 6 * f1 + 3 * m1, B = -6 * f0 - 4 * m0 + 6 * f1 - 2 * m1, C = m0;
    // H'(u) = A u^2 + B u + C
    auto H = [&](double u) {
      const double u2 = u * u, u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * f0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * f1 + (u3 - u2) * m1;
    };
    double roots[2];
    int nr = 0;
    if (std::abs(A) < 1e-300) {
      if (B != 0.0) roots[nr++] = -C / B;
    } else {
      const double disc = B * B - 4 * A * C;
      if (disc >= 0.0) {
        const double sq = std::sqrt(disc);
        roots[nr++] = (-B + sq) / (2 * A);
        roots[nr++] = (-B - sq) / (2 * A);
      }
    }
    for (int i = 0; i < nr; ++i)
      if (roots[i] > 0.0 && roots[i] < 1.0 && H(roots[i]) < thr) return true;
    return false;
  }

  // Extrema of y strictly inside (a, b), in time order.
  void extrema(const Node& a, const Node& b, double sa, double sb, int depth, bool skip_dip) {
    if (sa == 0.0) sa = -sb;  // an exact zero of y' at a node: treat as a change
    if (sb == 0.0) return;  // the node itself is the extremum, and a point
    if (sa != sb) {
      const double t = solve_extremum(a.t, b.t);
      double v[1];
      cf_.eval(t, 0, v);
      points_.push_back({t, v[0]});
      return;
    }
    if (skip_dip || depth >= 4 || !may_dip(a, b, sa)) return;
    constexpr int parts = 4;
    Node prev = a;
    double sprev = sa;
    for (int i = 1; i <= parts; ++i) {
      const Node next = i == parts ? b : node(a.t + (b.t - a.t) * i / parts);
      const double snext = i == parts ? sb : (next.d1 > 0 ? 1.0 : (next.d1 < 0 ? -1.0 : 0.0));
      extrema(prev, next, sprev, snext, depth + 1, false);
      if (i < parts) points_.push_back({next.t, next.y});
      prev = next;
      sprev = snext;
    }
  }

  // Grid to the horizon, stopping early (true) once the envelope proves that nothing later
  // matters.
  bool build(double dir, double hi) {
    nodes_.clear();
    points_.clear();
    const double h0 = 0.05 / std::max(cf_.zero_scale, 1e-300);
    const double t_dec = cf_.t_decreasing();
    Node first = node(0.0);
    first.y = cf_.y0;
    // The derivatives below the relative degree vanish at 0+, the first that does not is the
    // leading numerator coefficient (a denominator stored monic).
    if (cf_.rel_degree >= 1) first.d1 = cf_.rel_degree == 1 ? cf_.lead : 0.0;
    if (cf_.rel_degree >= 2) first.d2 = cf_.rel_degree == 2 ? cf_.lead : 0.0;
    nodes_.push_back(first);
    points_.push_back({first.t, first.y});
    const double yf = cf_.y_final;
    double e_max = std::abs(first.y - yf), y_hi = first.y * dir, absmax = std::abs(first.y);
    double s_max = -inf, s_min = inf;  // y after the upper rise level (nodes only: lower bounds)
    bool risen = dir * (first.y - hi) >= 0.0;
    if (risen) s_max = s_min = first.y;
    double t = 0.0;
    while (t < horizon_) {
      double h = std::max(h0, 0.25 * t);
      for (const Mode& m : cf_.modes)
        if (m.life > t) h = std::min(h, m.cap);
      const double t_next = std::min(horizon_, t + h);
      const Node b = node(t_next);
      const std::size_t k = nodes_.size() - 1;
      const std::size_t before = points_.size();
      extrema(nodes_[k], b, sgn_d1(k), b.d1 > 0 ? 1.0 : (b.d1 < 0 ? -1.0 : 0.0), 0, k == 0 && cf_.rel_degree >= 2);
      nodes_.push_back(b);
      points_.push_back({b.t, b.y});
      for (std::size_t i = before; i < points_.size(); ++i) {
        const double y = points_[i].y;
        e_max = std::max(e_max, std::abs(y - yf));
        y_hi = std::max(y_hi, dir * y);
        absmax = std::max(absmax, std::abs(y));
        if (!risen && dir * (y - hi) >= 0.0) risen = true;
        if (risen) {
          s_max = std::max(s_max, y);
          s_min = std::min(s_min, y);
        }
      }
      t = t_next;
      if (t >= t_dec && risen) {
        const double e = cf_.envelope(t);
        if (e < opt_.settling_threshold * e_max && absmax >= std::abs(yf) + e && y_hi >= dir * yf + e &&
            s_max >= yf + e && s_min <= yf - e && e < std::abs(yf)) {
          sort_points();
          return true;
        }
      }
    }
    sort_points();
    return false;
  }
  // Points are in time order except for subdivision nodes pushed before their cell's extrema.
  void sort_points() {
    std::sort(points_.begin(), points_.end(), [](const Point& a, const Point& b) { return a.t < b.t; });
  }

  void characterise(StepInfo& info, double dir, double lo, double hi) {
    const double yf = cf_.y_final;
    const std::vector<Point>& P = points_;
    const std::size_t n = P.size();
    auto first_arrival = [&](double level) {
      for (std::size_t j = 0; j < n; ++j) {
        if (dir * (P[j].y - level) < 0.0) continue;
        if (j == 0) return P[0].t;
        return solve_level(P[j - 1].t, P[j].t, level);
      }
      return inf;
    };
    const double t_lo = first_arrival(lo), t_hi = first_arrival(hi);
    info.rise_time = t_hi - t_lo;

    // Extremes over [0, t_end] are at the points; beyond, y is within the envelope of y_final
    // and approaches it (the limit counts for a supremum that is not attained).
    double y_max = -inf, y_min = inf, pk = -1.0, t_pk = inf;
    e_peak_ = 0.0;
    for (const Point& q : P) {
      y_max = std::max(y_max, dir * q.y);
      y_min = std::min(y_min, dir * q.y);
      if (std::abs(q.y) > pk) {
        pk = std::abs(q.y);
        t_pk = q.t;
      }
      e_peak_ = std::max(e_peak_, std::abs(q.y - yf));
    }
    const double nz = cf_.noise;
    if (pk <= std::abs(yf) + nz) {
      // Never above the limit: the peak is |y_final|, approached as t -> inf, unless the response
      // ties it on the other side (y = -y_final, as y(0+) of (1 - s)/(1 + s)).
      pk = std::abs(yf);
      t_pk = inf;
      for (const Point& q : P)
        if (std::abs(q.y) >= pk - nz && std::abs(q.y - yf) > pk) {
          t_pk = q.t;
          break;
        }
    }
    info.peak = pk;
    info.peak_time = t_pk;
    const double over = y_max - dir * yf, under = -y_min;
    info.overshoot = over > nz ? 100.0 * over / std::abs(yf) : 0.0;
    info.undershoot = under > nz ? 100.0 * under / std::abs(yf) : 0.0;

    const double band = opt_.settling_threshold * e_peak_;
    std::size_t last_out = n;
    for (std::size_t j = n; j-- > 0;)
      if (std::abs(P[j].y - yf) > band) {
        last_out = j;
        break;
      }
    if (last_out == n) info.settling_time = 0.0;
    else if (last_out + 1 == n) info.settling_time = inf;  // not reached within the horizon (cannot happen)
    else {
      const double level = yf + (P[last_out].y > yf ? band : -band);
      info.settling_time = solve_level(P[last_out].t, P[last_out + 1].t, level);
    }

    if (std::isinf(t_hi)) {
      info.settling_min = info.settling_max = yf;
      return;
    }
    double smin = std::min(hi, yf), smax = std::max(hi, yf);
    for (const Point& q : P)
      if (q.t >= t_hi) {
        smin = std::min(smin, q.y);
        smax = std::max(smax, q.y);
      }
    info.settling_min = smin;
    info.settling_max = smax;
  }

  ClosedForm cf_;
  const StepInfoOptions& opt_;
  double horizon_ = 0.0;
  double e_peak_ = 0.0;
  std::vector<Node> nodes_;
  std::vector<Point> points_;
};

// ---------------------------------------------------------------------------------------------
// Sampled responses: discrete models (at their samples) and data (interpolated linearly).
StepInfo characterise_samples(const std::vector<double>& t, const std::vector<double>& y, double y0, double y_final,
                              const StepInfoOptions& opt, bool interpolate, bool tail_certified, bool deadbeat) {
  check_options(opt);
  StepInfo info;
  const std::size_t n = y.size();
  const double change = y_final - y0;
  info.steady_state = y_final;
  if (std::abs(change) <= 1e-12 * std::max(1.0, std::abs(y_final))) {
    info.status = StepInfo::Status::no_change;
    return info;
  }
  const double dir = change > 0 ? 1.0 : -1.0;
  double amp = std::abs(y_final);
  for (double v : y) amp = std::max(amp, std::abs(v));
  const double nz = tail_certified ? 64.0 * eps * amp : 0.0;

  // Crossing of level (in the rising direction) between samples k-1 and k.
  auto crossing = [&](std::size_t k, double level) {
    if (k == 0 || !interpolate) return t[k];
    const double f = (level - y[k - 1]) / (y[k] - y[k - 1]);
    return t[k - 1] + f * (t[k] - t[k - 1]);
  };

  const double lo = y0 + opt.rise_low * change, hi = y0 + opt.rise_high * change;
  std::size_t k_lo = n, k_hi = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (k_lo == n && dir * (y[k] - lo) >= 0) k_lo = k;
    if (dir * (y[k] - hi) >= 0) {
      k_hi = k;
      break;
    }
  }
  if (k_hi == n && !tail_certified) {
    info.status = StepInfo::Status::not_settled;
    return info;
  }
  info.rise_time = k_hi == n ? inf : crossing(k_hi, hi) - crossing(k_lo, lo);

  std::size_t k_peak = 0, k_max = 0, k_min = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (std::abs(y[k]) > std::abs(y[k_peak])) k_peak = k;
    if (dir * y[k] > dir * y[k_max]) k_max = k;
    if (dir * y[k] < dir * y[k_min]) k_min = k;
  }
  auto refine_extremum = [&](std::size_t k, double& tk, double& yk) {
    tk = t[k];
    yk = y[k];
    if (!interpolate || k == 0 || k + 1 >= n) return;
    // Vertex of the parabola through the three samples.
    const double a = y[k - 1], b = y[k], c = y[k + 1];
    const double denom = a - 2 * b + c;
    if (denom == 0.0) return;
    const double off = 0.5 * (a - c) / denom;
    const double h = t[k + 1] - t[k];
    tk = t[k] + off * h;
    yk = b - 0.25 * (a - c) * off;
  };
  double t_max, y_max, t_min, y_min, t_pk, y_pk;
  refine_extremum(k_max, t_max, y_max);
  refine_extremum(k_min, t_min, y_min);
  refine_extremum(k_peak, t_pk, y_pk);
  info.peak = std::abs(y_pk);
  info.peak_time = t_pk;
  if (tail_certified && std::abs(y_pk) <= std::abs(y_final) + nz) {
    // The samples never exceed the limit: the peak is the limit, reached only by a deadbeat
    // response (all poles at the origin), approached as t -> inf otherwise.
    info.peak = std::abs(y_final);
    info.peak_time = inf;
    if (deadbeat)
      for (std::size_t k = 0; k < n; ++k)
        if (std::abs(y[k]) >= std::abs(y_final) - nz) {
          info.peak_time = t[k];
          break;
        }
  }
  const double over = dir * (y_max - y_final), under = -dir * (y_min - y0);
  info.overshoot = over > nz ? 100.0 * over / std::abs(change) : 0.0;
  info.undershoot = under > nz ? 100.0 * under / std::abs(change) : 0.0;

  double e_peak = 0.0;
  for (std::size_t k = 0; k < n; ++k) e_peak = std::max(e_peak, std::abs(y[k] - y_final));
  e_peak = std::max({e_peak, std::abs(y_max - y_final), std::abs(y_min - y_final)});
  const double band = opt.settling_threshold * e_peak;
  std::size_t k_last_out = n;  // last sample outside the band
  for (std::size_t k = n; k-- > 0;) {
    if (std::abs(y[k] - y_final) > band) {
      k_last_out = k;
      break;
    }
  }
  if (k_last_out + 1 >= n && k_last_out != n) {
    info.status = StepInfo::Status::not_settled;
    return info;
  }
  if (k_last_out == n) {
    info.settling_time = t[0];
  } else {
    const std::size_t k = k_last_out + 1;
    const double level = y_final + (y[k_last_out] > y_final ? band : -band);
    if (interpolate) {
      const double f = (level - y[k - 1]) / (y[k] - y[k - 1]);
      info.settling_time = t[k - 1] + f * (t[k] - t[k - 1]);
    } else {
      info.settling_time = t[k];
    }
  }
  if (k_hi == n) {
    info.settling_min = info.settling_max = y_final;
    return info;
  }
  info.settling_min = info.settling_max = y[k_hi];
  for (std::size_t k = k_hi; k < n; ++k) {
    info.settling_min = std::min(info.settling_min, y[k]);
    info.settling_max = std::max(info.settling_max, y[k]);
  }
  if (k_max >= k_hi) {
    info.settling_max = std::max(info.settling_max, y_max);
    info.settling_min = std::min(info.settling_min, y_max);
  }
  if (tail_certified) {  // the limit is approached after the last sample
    info.settling_min = std::min(info.settling_min, y_final);
    info.settling_max = std::max(info.settling_max, y_final);
  }
  return info;
}

// Discrete step response y[k] = y_final + C A^k (x0 - x_ss), simulated sample by sample from
// the difference equation until a Lyapunov certificate bounds every later error: with
// A^T P A - P = -I, V(e) = e^T P e decreases along the error e[k] = A^k e0, and
// |C e|^2 <= (C P^-1 C^T) V(e), so once sqrt(C P^-1 C^T V(e[k])) is below the tolerance no
// later sample leaves it.
StepInfo discrete_step_info(const TransferFunction& sys, const Roots& p, const StepInfoOptions& opt) {
  check_options(opt);
  const double yf = dcgain(sys);
  const Poly& num = sys.num();
  const Poly& den = sys.den();
  const std::size_t n = den.size() - 1;
  StepInfo info;
  info.steady_state = yf;
  double amp = std::abs(yf);
  for (double b : num) amp = std::max(amp, std::abs(b));
  if (std::abs(yf) <= 1e-12 * std::max(1.0, amp)) {
    info.status = StepInfo::Status::no_change;
    return info;
  }
  bool deadbeat = true;
  for (const Complex& x : p)
    if (std::abs(x) > 1e-12) deadbeat = false;
  // Observer-form state: x[k+1] = A x[k] + B u, y = C x + D u, A with -a_i in its first column.
  Poly b(n + 1, 0.0);
  std::copy(num.begin(), num.end(), b.begin() + static_cast<std::ptrdiff_t>(n + 1 - num.size()));
  const double d = b[0];
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  Eigen::VectorXd B(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    A(ii, 0) = -den[i + 1];
    if (i + 1 < n) A(ii, ii + 1) = 1.0;
    B(ii) = b[i + 1] - den[i + 1] * d;
  }
  const auto N = static_cast<Eigen::Index>(n);
  double gain2 = 0.0;  // C P^-1 C^T with C = e_1^T
  Eigen::MatrixXd P;
  if (n > 0) {
    Eigen::MatrixXd K = Eigen::kroneckerProduct(A.transpose(), A.transpose()).eval();
    K -= Eigen::MatrixXd::Identity(N * N, N * N);
    const Eigen::VectorXd pv = K.partialPivLu().solve(-Eigen::MatrixXd::Identity(N, N).reshaped());
    P = pv.reshaped(N, N);
    P = 0.5 * (P + P.transpose()).eval();
    gain2 = P.ldlt().solve(Eigen::VectorXd::Unit(N, 0))(0);
  }
  Eigen::VectorXd xss = n > 0 ? Eigen::VectorXd((Eigen::MatrixXd::Identity(N, N) - A).partialPivLu().solve(B))
                              : Eigen::VectorXd();
  const double tol = 1e-12 * std::max(std::abs(yf), std::abs(d - yf));
  constexpr std::size_t max_samples = 10000000;
  std::vector<double> t, y;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(N), next(N);
  const double dir = yf > 0 ? 1.0 : -1.0, hi = opt.rise_high * yf;
  double e_max = 0.0, absmax = 0.0, y_hi = -inf, s_max = -inf, s_min = inf;
  bool certified = false, risen = false;
  for (std::size_t k = 0; k < max_samples; ++k) {
    const double yk = (n > 0 ? x(0) : 0.0) + d;
    t.push_back(static_cast<double>(k) * sys.ts());
    y.push_back(yk);
    e_max = std::max(e_max, std::abs(yk - yf));
    absmax = std::max(absmax, std::abs(yk));
    y_hi = std::max(y_hi, dir * yk);
    if (!risen && dir * (yk - hi) >= 0.0) risen = true;
    if (risen) {
      s_max = std::max(s_max, yk);
      s_min = std::min(s_min, yk);
    }
    if (n == 0) {
      certified = true;
      break;
    }
    if (k > 0 && (k < 64 || k % 8 == 0)) {
      // Every later sample is within `bound` of y_final: stop at the tolerance, or as soon as no
      // later sample can change a characteristic (inside the band, below the peak and the
      // extremes after the rise).
      const Eigen::VectorXd e = x - xss;
      const double bound = std::sqrt(std::max(0.0, gain2 * e.dot(P * e)));
      if (bound < tol || (risen && bound < opt.settling_threshold * e_max && absmax >= std::abs(yf) + bound &&
                          y_hi >= dir * yf + bound && s_max >= yf + bound && s_min <= yf - bound)) {
        certified = true;
        break;
      }
    }
    next.noalias() = A * x;
    next += B;
    x.swap(next);
  }
  if (!certified) {
    info.status = StepInfo::Status::not_settled;
    return info;
  }
  if (t.size() == 1) {  // a static gain: y = D from the first sample on
    t.push_back(sys.ts());
    y.push_back(d);
  }
  return characterise_samples(t, y, 0.0, yf, opt, false, true, deadbeat);
}

}  // namespace

StepInfo step_info(const std::vector<double>& t, const std::vector<double>& y, double y_final,
                   const StepInfoOptions& opt) {
  if (t.size() != y.size()) throw std::invalid_argument("step_info: t and y have different lengths");
  if (t.size() < 2) throw std::invalid_argument("step_info: need at least two samples");
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || !std::isfinite(y[k]))
      throw std::invalid_argument("step_info: sample " + std::to_string(k) + " is not finite");
    if (k > 0 && !(t[k] > t[k - 1])) throw std::invalid_argument("step_info: time must increase (sample " + std::to_string(k) + ")");
  }
  if (!std::isfinite(y_final)) throw std::invalid_argument("step_info: final value is not finite");
  return characterise_samples(t, y, y.front(), y_final, opt, true, false, false);
}

StepInfo step_info(const TransferFunction& sys, const StepInfoOptions& opt) {
  if (!sys.is_proper()) throw std::invalid_argument("step_info: model is improper (more zeros than poles)");
  check_options(opt);
  const Roots p = poles(sys);
  StepInfo info;
  for (const Complex& pi : p) {
    const double margin = sys.is_discrete() ? std::abs(pi) - 1.0 : pi.real();
    const double tol = 1e-10 * std::max(1.0, std::abs(pi));
    if (margin > tol) {
      info.status = StepInfo::Status::unstable;
      return info;
    }
    if (margin > -tol) info.status = StepInfo::Status::not_settled;
  }
  if (info.status != StepInfo::Status::ok) return info;
  if (sys.is_discrete()) return discrete_step_info(sys, p, opt);

  ClosedForm cf = make_closed_form(sys, p);
  info.steady_state = cf.y_final;
  if (std::abs(cf.y_final) <= 1e-12 * std::max(std::abs(cf.y0), cf.noise / (64.0 * eps))) {
    info.status = StepInfo::Status::no_change;
    return info;
  }
  if (cf.modes.empty()) {  // a static gain: y = y_final from 0+ on
    info.rise_time = 0.0;
    info.settling_time = 0.0;
    info.settling_min = info.settling_max = info.peak = cf.y_final;
    info.peak = std::abs(cf.y_final);
    info.peak_time = 0.0;
    return info;
  }
  return ExactStep(std::move(cf), opt).run();
}

}  // namespace microrov::lti
