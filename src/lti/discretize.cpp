#include "microrov/lti/discretize.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace microrov::lti {

using Eigen::Index;
using Eigen::MatrixXd;

Method parse_method(const std::string& name) {
  if (name == "zoh") return Method::zoh;
  if (name == "foh") return Method::foh;
  if (name == "tustin" || name == "bilinear") return Method::tustin;
  throw std::invalid_argument("unknown discretisation method '" + name + "' (use zoh, foh or tustin)");
}

const char* to_string(Method m) {
  switch (m) {
    case Method::zoh: return "zoh";
    case Method::foh: return "foh";
    case Method::tustin: return "tustin";
  }
  return "?";
}

namespace {

void require_positive_ts(double ts) {
  if (!(ts > 0.0) || !std::isfinite(ts)) throw std::invalid_argument("c2d: sample time must be a positive number");
}

// Tustin's a = T/2, or tan(wT/2)/w with pre-warping at w.
double tustin_a(double ts, double w) {
  if (w <= 0.0) return ts / 2.0;
  if (w * ts / 2.0 >= M_PI / 2.0) throw std::invalid_argument("tustin: pre-warp frequency must be below the Nyquist frequency");
  return std::tan(w * ts / 2.0) / w;
}

// Coefficients (and matrix entries) that vanish to this, relative to the largest, are round-off.
constexpr double roundoff = 1e3 * std::numeric_limits<double>::epsilon();

std::string complex_str(std::complex<double> z) {
  std::ostringstream os;
  os.precision(6);
  os << z.real();
  if (z.imag() != 0.0) os << (z.imag() < 0 ? " - " : " + ") << std::abs(z.imag()) << "i";
  return os.str();
}

}  // namespace

void expm_integral(const MatrixXd& a, double t, MatrixXd& phi, MatrixXd& gamma) {
  const Index n = a.rows();
  // exp([[A, I], [0, 0]] t) = [[exp(At), int_0^t exp(A tau) d tau], [0, I]].
  MatrixXd m = MatrixXd::Zero(2 * n, 2 * n);
  m.topLeftCorner(n, n) = a * t;
  m.topRightCorner(n, n) = MatrixXd::Identity(n, n) * t;
  const MatrixXd e = m.exp();
  phi = e.topLeftCorner(n, n);
  gamma = e.topRightCorner(n, n);
}

StateSpace c2d(const StateSpace& sys, double ts, const C2dOptions& opt) {
  if (sys.is_discrete()) throw std::invalid_argument("c2d: model is already discrete");
  require_positive_ts(ts);
  const Index n = sys.order(), m = sys.inputs();
  const MatrixXd& a = sys.a;
  const MatrixXd& b = sys.b;
  switch (opt.method) {
    case Method::zoh: {
      MatrixXd phi, gamma;
      expm_integral(a, ts, phi, gamma);
      return StateSpace(phi, gamma * b, sys.c, sys.d, ts);
    }
    case Method::foh: {
      // exp([[A, B, 0], [0, 0, I/T], [0, 0, 0]] T) holds Phi, Gamma1 and Gamma2 (the ramp part).
      MatrixXd big = MatrixXd::Zero(n + 2 * m, n + 2 * m);
      big.block(0, 0, n, n) = a * ts;
      big.block(0, n, n, m) = b * ts;
      big.block(n, n + m, m, m) = MatrixXd::Identity(m, m);
      const MatrixXd e = big.exp();
      const MatrixXd phi = e.block(0, 0, n, n);
      const MatrixXd g1 = e.block(0, n, n, m);
      const MatrixXd g2 = e.block(0, n + m, n, m);
      // State xi = x - Gamma2 u turns the non-causal ramp into a proper discrete model.
      return StateSpace(phi, g1 + phi * g2 - g2, sys.c, sys.d + sys.c * g2, ts);
    }
    case Method::tustin: {
      const double k = tustin_a(ts, opt.prewarp_rad_s);
      const MatrixXd i_minus = MatrixXd::Identity(n, n) - k * a;
      const Eigen::PartialPivLU<MatrixXd> lu(i_minus);
      if (std::abs(i_minus.determinant()) < 1e-300)
        throw std::invalid_argument("c2d(tustin): the model has a pole at s = 2/Ts");
      const MatrixXd inv = lu.inverse();
      const MatrixXd ad = inv * (MatrixXd::Identity(n, n) + k * a);
      const MatrixXd bd = inv * b;
      const MatrixXd cd = 2.0 * k * sys.c * inv;
      const MatrixXd dd = sys.d + k * sys.c * inv * b;
      return StateSpace(ad, bd, cd, dd, ts);
    }
  }
  throw std::logic_error("c2d: unknown method");
}

TransferFunction c2d(const TransferFunction& sys, double ts, const C2dOptions& opt) {
  if (sys.is_discrete()) throw std::invalid_argument("c2d: model is already discrete");
  return ss2tf(c2d(tf2ss(sys), ts, opt));
}

namespace {

// Real logarithm of the discrete transition matrix, for d2c(zoh/foh). Refuses eigenvalues at 0 or
// on the negative real axis, unless add_states: then the model is first put in real modal form and
// each negative real mode is doubled (the copy is neither controllable nor observable).
struct LogResult {
  MatrixXd a, b, c;  // continuous A and the (possibly augmented) discrete B and C
};

// Eigenvalues at z = 0, which have no logarithm: one within 1e-9 of the origin, or a cluster of m
// within the (eps ||A||)^(1/m) to which round-off splits an m-fold zero eigenvalue.
void refuse_poles_at_origin(const Eigen::VectorXcd& ev, double scale) {
  std::vector<double> mag;
  for (Index i = 0; i < ev.size(); ++i) mag.push_back(std::abs(ev[i]) / scale);
  std::sort(mag.begin(), mag.end());
  for (std::size_t m = mag.size(); m >= 1; --m) {
    const double radius = std::max(1e-9, std::pow(roundoff, 1.0 / static_cast<double>(m)));
    if (mag[m - 1] > radius) continue;
    std::ostringstream os;
    os.precision(3);
    if (m == 1)
      os << "d2c: pole at z = 0 (|z| = " << mag[0] * scale << ", a pure delay) has no continuous-time equivalent";
    else
      os << "d2c: " << m << " poles at z = 0 (a cluster of |z| <= " << mag[m - 1] * scale
         << ", round-off of a " << m << "-fold pole at the origin: a pure delay) have no continuous-time equivalent";
    throw std::domain_error(os.str());
  }
}

LogResult real_log(const StateSpace& sys, bool add_states) {
  const Index n = sys.order();
  const double ts = sys.ts;
  Eigen::EigenSolver<MatrixXd> es(sys.a, true);
  if (es.info() != Eigen::Success) throw std::runtime_error("d2c: eigenvalue iteration did not converge");
  const auto& ev = es.eigenvalues();
  const double tol = 1e-9 * std::max(1.0, sys.a.norm());
  refuse_poles_at_origin(ev, std::max(1.0, sys.a.norm()));
  bool negative = false;
  for (Index i = 0; i < n; ++i) {
    if (std::abs(ev[i].imag()) <= tol && ev[i].real() < 0.0) {
      if (!add_states)
        throw std::domain_error("d2c: pole at z = " + complex_str(ev[i]) +
                                " on the negative real axis has no real continuous equivalent of the same order"
                                " (allow extra states to map it to a complex pair)");
      negative = true;
    }
  }
  if (!negative) {
    const MatrixXd a = sys.a.log() / ts;
    if (!a.allFinite()) throw std::domain_error("d2c: matrix logarithm failed");
    // exp(A Ts) must give the discrete A back: the logarithm of a nearly defective matrix can fail.
    const double miss = ((a * ts).exp() - sys.a).norm() / std::max(1.0, sys.a.norm());
    if (!(miss <= d2c_tolerance)) {
      std::ostringstream os;
      os.precision(3);
      os << "d2c: the matrix logarithm is inaccurate (exp(A Ts) misses the discrete A by " << miss << ", relative)";
      throw std::domain_error(os.str());
    }
    return {a, sys.b, sys.c};
  }
  // Real modal form: V^-1 Ad V block diagonal with 1x1 real and 2x2 [[re, im], [-im, re]] blocks.
  const Eigen::MatrixXcd vc = es.eigenvectors();
  MatrixXd v(n, n);
  std::vector<std::pair<Index, int>> blocks;  // start column and kind: 0 real, 1 complex, 2 negative
  for (Index i = 0; i < n; ++i) {
    if (std::abs(ev[i].imag()) <= tol) {
      v.col(i) = vc.col(i).real();
      blocks.emplace_back(i, ev[i].real() < 0.0 ? 2 : 0);
    } else {
      v.col(i) = vc.col(i).real();
      v.col(i + 1) = vc.col(i).imag();
      blocks.emplace_back(i, 1);
      ++i;
    }
  }
  const Eigen::FullPivLU<MatrixXd> lu(v);
  if (!lu.isInvertible() || lu.rcond() < 1e-10)
    throw std::domain_error("d2c: model with negative real poles is not diagonalisable; cannot add states");
  const MatrixXd vinv = lu.inverse();
  const MatrixXd bm = vinv * sys.b, cm = sys.c * v;
  Index extra = 0;
  for (const auto& blk : blocks) extra += blk.second == 2 ? 1 : 0;
  const Index na = n + extra;
  MatrixXd a = MatrixXd::Zero(na, na), b = MatrixXd::Zero(na, sys.inputs()), c = MatrixXd::Zero(sys.outputs(), na);
  Index row = 0;
  for (const auto& [col, kind] : blocks) {
    const std::complex<double> z = ev[col];
    if (kind == 0) {
      a(row, row) = std::log(z.real()) / ts;
      b.row(row) = bm.row(col);
      c.col(row) = cm.col(col);
      row += 1;
    } else {
      // 2x2 block [[re, im], [-im, re]] = |z| R(-arg z) in the eigenvector basis (Re v, Im v).
      const double mag = std::abs(z);
      const double arg = kind == 2 ? M_PI : std::arg(z);
      a(row, row) = a(row + 1, row + 1) = std::log(mag) / ts;
      a(row, row + 1) = arg / ts;
      a(row + 1, row) = -arg / ts;
      if (kind == 1) {
        b.middleRows(row, 2) = bm.middleRows(col, 2);
        c.middleCols(row, 2) = cm.middleCols(col, 2);
      } else {
        b.row(row) = bm.row(col);  // the doubled state gets no input and no output
        c.col(row) = cm.col(col);
      }
      row += 2;
    }
  }
  return {a, b, c};
}

}  // namespace

StateSpace d2c(const StateSpace& sys, const D2cOptions& opt) {
  if (!sys.is_discrete()) throw std::invalid_argument("d2c: model is already continuous");
  const double ts = sys.ts;
  switch (opt.method) {
    case Method::zoh: {
      LogResult l = real_log(sys, opt.add_states);
      MatrixXd phi, gamma;
      expm_integral(l.a, ts, phi, gamma);  // Bd = Gamma B  =>  B = Gamma^-1 Bd
      const MatrixXd b = Eigen::PartialPivLU<MatrixXd>(gamma).solve(l.b);
      if (!b.allFinite()) throw std::domain_error("d2c: the hold's integral of exp(A t) is singular (no continuous B)");
      return StateSpace(l.a, b, l.c, sys.d, 0.0);
    }
    case Method::foh: {
      if (opt.add_states) throw std::invalid_argument("d2c(foh): extra states are only supported with zoh");
      LogResult l = real_log(sys, false);
      const Index n = sys.order();
      MatrixXd big = MatrixXd::Zero(3 * n, 3 * n);
      big.block(0, 0, n, n) = l.a * ts;
      big.block(0, n, n, n) = MatrixXd::Identity(n, n) * ts;
      big.block(n, 2 * n, n, n) = MatrixXd::Identity(n, n);
      const MatrixXd e = big.exp();
      const MatrixXd phi = e.block(0, 0, n, n), m1 = e.block(0, n, n, n), m2 = e.block(0, 2 * n, n, n);
      // Bd = (M1 + (Phi - I) M2) B and Dd = D + C M2 B, the inverse of c2d(foh).
      const MatrixXd k = m1 + (phi - MatrixXd::Identity(n, n)) * m2;
      const MatrixXd b = Eigen::PartialPivLU<MatrixXd>(k).solve(sys.b);
      if (!b.allFinite()) throw std::domain_error("d2c(foh): the hold's input matrix is singular (no continuous B)");
      return StateSpace(l.a, b, sys.c, sys.d - sys.c * m2 * b, 0.0);
    }
    case Method::tustin: {
      const Index n = sys.order();
      const double k = tustin_a(ts, opt.prewarp_rad_s);
      const MatrixXd i_plus = sys.a + MatrixXd::Identity(n, n);
      const Eigen::FullPivLU<MatrixXd> lu(i_plus);
      if (n > 0 && (!lu.isInvertible() || lu.rcond() < 1e-12))
        throw std::domain_error("d2c(tustin): pole at z = -1 has no continuous equivalent");
      const MatrixXd inv = n > 0 ? MatrixXd(lu.inverse()) : MatrixXd(0, 0);
      const MatrixXd a = (sys.a - MatrixXd::Identity(n, n)) * inv / k;
      const MatrixXd b = 2.0 * inv * sys.b;
      const MatrixXd c = sys.c * inv / k;
      const MatrixXd d = sys.d - sys.c * inv * sys.b;
      return StateSpace(a, b, c, d, 0.0);
    }
  }
  throw std::logic_error("d2c: unknown method");
}

TransferFunction c2d(const DelayedTransferFunction& sys, double ts, const C2dOptions& opt) {
  require_positive_ts(ts);
  if (!(sys.delay_s >= 0.0) || !std::isfinite(sys.delay_s))
    throw std::invalid_argument("c2d: a delay must be a non-negative number of seconds");
  const double samples = std::round(sys.delay_s / ts);
  if (std::abs(sys.delay_s - samples * ts) > 1e-9 * std::max(ts, sys.delay_s)) {
    std::ostringstream os;
    os << "c2d: a delay of " << sys.delay_s << " s is not a whole number of samples of " << ts
       << " s (fractional delays are not supported)";
    throw std::invalid_argument(os.str());
  }
  const TransferFunction d = c2d(sys.tf, ts, opt);
  Poly den = d.den();
  den.resize(den.size() + static_cast<std::size_t>(samples), 0.0);  // z^-k
  return TransferFunction(d.num(), std::move(den), ts);
}

DelayedTransferFunction extract_delay(const TransferFunction& sys) {
  if (!sys.is_discrete()) throw std::invalid_argument("extract_delay: model is continuous");
  Poly num = sys.num(), den = sys.den();
  if (num.size() == 1 && num[0] == 0.0) return {TransferFunction(num, {1.0}, sys.ts()), 0.0};
  // Poles at z = 0 from the coefficients, not from roots: an m-fold root at the origin is split by
  // round-off to |z| ~ eps^(1/m), far enough out to pass for a very fast pole.
  const std::size_t at_origin = roots_at_origin(den, roundoff);
  const std::size_t cancelled = std::min(at_origin, roots_at_origin(num, roundoff));
  const std::size_t delay = at_origin - cancelled;
  den.resize(den.size() - at_origin);
  num.resize(num.size() - cancelled);
  if (num.size() > den.size()) {
    const std::size_t left = num.size() - den.size();
    std::ostringstream os;
    os << "d2c: of the model's " << delay << " poles at z = 0 only " << delay - left
       << " can be a delay: its numerator's degree exceeds the rest of its denominator's by " << left
       << ", so " << (left == 1 ? "one stays a pole" : std::to_string(left) + " stay poles")
       << " at the origin, part of a moving average (a sum of delayed terms, as in an FIR model)"
          " that no continuous model with a single dead time samples to";
    throw std::domain_error(os.str());
  }
  return {TransferFunction(num, den, sys.ts()), static_cast<double>(delay) * sys.ts()};
}

DelayedTransferFunction d2c_with_delay(const TransferFunction& sys, const D2cOptions& opt) {
  if (!sys.is_discrete()) throw std::invalid_argument("d2c: model is already continuous");
  const DelayedTransferFunction split = extract_delay(sys);
  const TransferFunction& h = split.tf;
  if (h.order() == 0) return {TransferFunction::gain(h.num()[0]), split.delay_s};
  const TransferFunction c = ss2tf(d2c(tf2ss(h), opt));
  // Never return a model that does not sample back to the one given.
  const double miss = coefficient_mismatch(c2d(c, h.ts(), {opt.method, opt.prewarp_rad_s}), h);
  if (!(miss <= d2c_tolerance)) {
    std::ostringstream os;
    os.precision(3);
    os << "d2c: no accurate continuous equivalent: sampled back with c2d the result misses the model by " << miss
       << " (relative, in its coefficients)";
    throw std::domain_error(os.str());
  }
  return {c, split.delay_s};
}

TransferFunction d2c(const TransferFunction& sys, const D2cOptions& opt) {
  DelayedTransferFunction r = d2c_with_delay(sys, opt);
  if (r.delay_s > 0.0) {
    const long samples = std::lround(r.delay_s / sys.ts());
    std::ostringstream os;
    os << "d2c: " << (samples == 1 ? "a pole" : std::to_string(samples) + " poles") << " at z = 0: a pure delay of "
       << samples << (samples == 1 ? " sample" : " samples") << " (" << r.delay_s
       << " s), which a transfer function cannot hold (d2c_with_delay returns it as a dead time)";
    throw std::domain_error(os.str());
  }
  return r.tf;
}

}  // namespace microrov::lti
