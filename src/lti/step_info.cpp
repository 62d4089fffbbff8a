#include "microrov/lti/step_info.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "microrov/lti/time_response.hpp"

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

// y(t) = y_final + sum r_i exp(p_i t): the step response of a proper model with distinct, non-zero
// poles (partial fractions of G(s)/s). A conjugate pair is kept once with its residue doubled
// (the sum is the real part). Complex arithmetic is written out: std::complex's multiplication
// guards against NaN/Inf and is several times slower.
struct ModalStep {
  double y_final = 0.0;
  std::vector<double> re_r, im_r, re_p, im_p;

  // Value and first two derivatives at t.
  void eval(double t, double& y, double& dy, double& ddy) const {
    y = y_final;
    dy = ddy = 0.0;
    for (std::size_t i = 0; i < re_r.size(); ++i) {
      const double m = std::exp(re_p[i] * t);
      const double er = m * std::cos(im_p[i] * t), ei = m * std::sin(im_p[i] * t);
      const double vr = re_r[i] * er - im_r[i] * ei, vi = re_r[i] * ei + im_r[i] * er;  // r e^{pt}
      y += vr;
      const double d1r = vr * re_p[i] - vi * im_p[i], d1i = vr * im_p[i] + vi * re_p[i];
      dy += d1r;
      ddy += d1r * re_p[i] - d1i * im_p[i];
    }
  }
  double value(double t) const {
    double y, dy, ddy;
    eval(t, y, dy, ddy);
    return y;
  }

  // Samples at k dt, by complex recursion r_i w_i^k with w_i = exp(p_i dt).
  void sample(double dt, std::size_t n, std::vector<double>& t, std::vector<double>& y) const {
    const std::size_t m = re_r.size();
    std::vector<double> zr(re_r), zi(im_r), wr(m), wi(m);
    for (std::size_t i = 0; i < m; ++i) {
      const double e = std::exp(re_p[i] * dt);
      wr[i] = e * std::cos(im_p[i] * dt);
      wi[i] = e * std::sin(im_p[i] * dt);
    }
    t.resize(n);
    y.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      double acc = y_final;
      for (std::size_t i = 0; i < m; ++i) {
        acc += zr[i];
        const double r = zr[i] * wr[i] - zi[i] * wi[i];
        zi[i] = zr[i] * wi[i] + zi[i] * wr[i];
        zr[i] = r;
      }
      t[k] = static_cast<double>(k) * dt;
      y[k] = acc;
    }
  }
};

bool make_modal(const TransferFunction& sys, const Roots& p, ModalStep& m) {
  const double scale = [&] {
    double s = 1.0;
    for (const Complex& x : p) s = std::max(s, std::abs(x));
    return s;
  }();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(p[i]) < 1e-9 * scale) return false;
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (std::abs(p[i] - p[j]) < 1e-5 * scale) return false;  // (nearly) repeated: ill-conditioned
  }
  m.y_final = dcgain(sys);
  const Poly dden = polyder(sys.den());
  double biggest = 0.0;
  for (const Complex& pi : p) {
    if (pi.imag() < 0.0) continue;  // the upper member of the pair stands for both
    Complex r = polyval(sys.num(), pi) / (pi * polyval(dden, pi));
    if (pi.imag() > 0.0) r *= 2.0;
    m.re_r.push_back(r.real());
    m.im_r.push_back(r.imag());
    m.re_p.push_back(pi.real());
    m.im_p.push_back(pi.imag());
    biggest = std::max(biggest, std::abs(r));
  }
  // Huge residues that nearly cancel mean the closed form loses digits: sample instead.
  return biggest <= 1e6 * std::max(std::abs(m.y_final), 1e-300) || m.y_final == 0.0;
}

// Root of f on [a, b] (f(a), f(b) of opposite signs or zero) by Newton steps safeguarded by
// bisection. f returns value and derivative.
double solve_bracketed(const std::function<void(double, double&, double&)>& f, double a, double b) {
  double fa, dfa, fb, dfb;
  f(a, fa, dfa);
  f(b, fb, dfb);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double x = a - fa * (b - a) / (fb - fa);  // secant start
  for (int it = 0; it < 60; ++it) {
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
    if (std::abs(next - x) <= 1e-13 * std::max(1.0, std::abs(x))) return next;
    x = next;
  }
  return x;
}

// The common computation on samples; refine (when given) solves event times in closed form.
StepInfo characterise(const std::vector<double>& t, const std::vector<double>& y, double y_final,
                      const StepInfoOptions& opt, const ModalStep* modal, bool interpolate) {
  if (!(opt.settling_threshold > 0.0 && opt.settling_threshold < 1.0))
    throw std::invalid_argument("step_info: settling threshold must be in (0, 1)");
  if (!(opt.rise_low >= 0.0 && opt.rise_low < opt.rise_high && opt.rise_high <= 1.0))
    throw std::invalid_argument("step_info: rise limits must satisfy 0 <= low < high <= 1");
  StepInfo info;
  const std::size_t n = y.size();
  const double y0 = y.front();
  const double change = y_final - y0;
  info.steady_state = y_final;
  if (std::abs(change) <= 1e-12 * std::max(1.0, std::abs(y_final))) {
    info.status = StepInfo::Status::no_change;
    return info;
  }
  const double dir = change > 0 ? 1.0 : -1.0;

  // Crossing of level (in the rising direction) between samples k-1 and k.
  auto crossing = [&](std::size_t k, double level) {
    if (k == 0) return t[0];
    if (modal) {
      return solve_bracketed([&](double x, double& f, double& df) {
        double yy, d1, d2;
        modal->eval(x, yy, d1, d2);
        f = yy - level;
        df = d1;
      }, t[k - 1], t[k]);
    }
    if (!interpolate) return t[k];
    const double f = (level - y[k - 1]) / (y[k] - y[k - 1]);
    return t[k - 1] + f * (t[k] - t[k - 1]);
  };

  // Rise time: first arrivals at the low and high levels.
  const double lo = y0 + opt.rise_low * change, hi = y0 + opt.rise_high * change;
  std::size_t k_lo = n, k_hi = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (k_lo == n && dir * (y[k] - lo) >= 0) k_lo = k;
    if (dir * (y[k] - hi) >= 0) {
      k_hi = k;
      break;
    }
  }
  if (k_hi == n) {
    info.status = StepInfo::Status::not_settled;
    return info;
  }
  info.rise_time = crossing(k_hi, hi) - crossing(k_lo, lo);

  // Peak of |y| and extremes in the step direction.
  std::size_t k_peak = 0, k_max = 0, k_min = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (std::abs(y[k]) > std::abs(y[k_peak])) k_peak = k;
    if (dir * y[k] > dir * y[k_max]) k_max = k;
    if (dir * y[k] < dir * y[k_min]) k_min = k;
  }
  auto refine_extremum = [&](std::size_t k, double& tk, double& yk) {
    tk = t[k];
    yk = y[k];
    if (k == 0 || k + 1 >= n) return;
    if (modal) {
      double ya, da, dda, yb, db, ddb;
      modal->eval(t[k - 1], ya, da, dda);
      modal->eval(t[k + 1], yb, db, ddb);
      if ((da < 0) == (db < 0)) return;
      tk = solve_bracketed([&](double x, double& f, double& df) {
        double yy, d2;
        modal->eval(x, yy, f, d2);
        df = d2;
      }, t[k - 1], t[k + 1]);
      yk = modal->value(tk);
    } else if (interpolate) {
      // Vertex of the parabola through the three samples.
      const double a = y[k - 1], b = y[k], c = y[k + 1];
      const double denom = a - 2 * b + c;
      if (denom == 0.0) return;
      const double off = 0.5 * (a - c) / denom;
      const double h = t[k + 1] - t[k];
      tk = t[k] + off * h;
      yk = b - 0.25 * (a - c) * off;
    }
  };
  double t_max, y_max, t_min, y_min, t_pk, y_pk;
  refine_extremum(k_max, t_max, y_max);
  refine_extremum(k_min, t_min, y_min);
  refine_extremum(k_peak, t_pk, y_pk);
  info.peak = std::abs(y_pk);
  info.peak_time = t_pk;
  info.overshoot = 100.0 * std::max(0.0, dir * (y_max - y_final)) / std::abs(change);
  info.undershoot = 100.0 * std::max(0.0, -dir * (y_min - y0)) / std::abs(change);

  // Settling and min/max after the rise.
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
    if (modal) {
      info.settling_time = solve_bracketed([&](double x, double& f, double& df) {
        double yy, d1, d2;
        modal->eval(x, yy, d1, d2);
        f = yy - level;
        df = d1;
      }, t[k - 1], t[k]);
    } else if (interpolate) {
      const double f = (level - y[k - 1]) / (y[k] - y[k - 1]);
      info.settling_time = t[k - 1] + f * (t[k] - t[k - 1]);
    } else {
      info.settling_time = t[k];
    }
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
  return info;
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
  return characterise(t, y, y_final, opt, nullptr, true);
}

StepInfo step_info(const TransferFunction& sys, const StepInfoOptions& opt) {
  if (!sys.is_proper()) throw std::invalid_argument("step_info: model is improper (more zeros than poles)");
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

  TimeGrid g = default_time_grid(sys, p);
  ModalStep modal;
  const bool closed_form = !sys.is_discrete() && make_modal(sys, p, modal);
  const double y_final = dcgain(sys);
  // The default horizon covers seven time constants of the slowest mode; lengthen it if a response
  // with large residues is still outside the band at the end.
  for (int attempt = 0; attempt < 4; ++attempt) {
    std::vector<double> t, y;
    if (closed_form) {
      modal.sample(g.dt, static_cast<std::size_t>(std::ceil(g.t_final / g.dt)) + 1, t, y);
    } else {
      // Without the closed form the answer is interpolated: sample ten times finer.
      const double dt = sys.is_discrete() ? g.dt : std::max(g.dt / 10.0, g.t_final / 1e6);
      TimeResponse r = step(sys, {g.t_final, dt});
      t = std::move(r.t);
      y = std::move(r.y);
    }
    info = characterise(t, y, y_final, opt, closed_form ? &modal : nullptr, !sys.is_discrete());
    if (info.status != StepInfo::Status::not_settled) return info;
    g.t_final *= 2.0;
    if (!sys.is_discrete()) g.dt *= 2.0;
  }
  return info;
}

}  // namespace microrov::lti
