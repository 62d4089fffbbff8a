#include "microrov/lti/disk_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "microrov/lti/hinf_norm.hpp"

namespace microrov::lti {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

void require_skew(double skew) {
  if (!std::isfinite(skew)) throw std::invalid_argument("disk margin: the skew must be a finite number");
}

// S + (sigma - 1) / 2 as a state-space model: the D matrix shifted.
StateSpace shifted(const StateSpace& s, double skew) {
  Eigen::MatrixXd d = s.d;
  d.diagonal().array() += 0.5 * (skew - 1.0);
  return StateSpace(s.a, s.b, s.c, d, s.ts);
}
}  // namespace

double DiskMargin::gain_margin_low_db() const { return gain_margin_low > 0.0 ? 20.0 * std::log10(gain_margin_low) : -inf; }
double DiskMargin::gain_margin_high_db() const { return std::isinf(gain_margin_high) ? inf : 20.0 * std::log10(gain_margin_high); }

DiskMargin disk_margin_of(double alpha, double skew) {
  require_skew(skew);
  if (!(alpha >= 0.0)) throw std::invalid_argument("disk margin: alpha must be 0 or positive");
  DiskMargin m;
  m.alpha = alpha;
  m.skew = skew;
  if (alpha == 0.0) return m;
  if (std::isinf(alpha)) {  // S + (sigma - 1) / 2 vanishes: every factor is tolerated
    m.gain_margin_low = 0.0;
    m.gain_margin_high = inf;
    m.phase_margin_deg = 180.0;
    return m;
  }
  // The real points of the disk, f = (1 + (1 - s) d / 2) / (1 - (1 + s) d / 2) at d = -alpha, +alpha;
  // past alpha (1 + s) = 2 the disk contains infinite gain, past alpha (1 - s) = 2 zero gain. Within
  // the peak gain's relative accuracy of 2 (hinf_norm.hpp) the edge counts as reached: alpha = 2
  // computed as 2 - 4e-16 is gain 0 to inf, not [-319 dB, 319 dB].
  const double edge = 2.0 * (1.0 - 1e-9);
  const double lo = (2.0 - alpha * (1.0 - skew)) / (2.0 + alpha * (1.0 + skew));
  m.gain_margin_low = alpha * (1.0 - skew) >= edge ? 0.0 : std::max(0.0, lo);
  m.gain_margin_high = alpha * (1.0 + skew) >= edge ? inf : (2.0 + alpha * (1.0 - skew)) / (2.0 - alpha * (1.0 + skew));
  // The unit-circle points f = exp(j phi) inside the disk: d = 2 (f - 1) / ((1 - s) + (1 + s) f) with
  // |d| < alpha, which is cos(phi) >= (4 - a^2 (1 + s^2)) / (4 + a^2 (1 - s^2)). At s = 0 this is
  // phi = 2 atan(alpha / 2).
  const double a2 = alpha * alpha;
  const double den = 4.0 + a2 * (1.0 - skew * skew);
  const double c = den > 0.0 ? (4.0 - a2 * (1.0 + skew * skew)) / den : -1.0;
  m.phase_margin_deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  return m;
}

DiskMargin diskmargin_from_sensitivity(const StateSpace& sensitivity, double skew) {
  require_skew(skew);
  if (sensitivity.inputs() != 1 || sensitivity.outputs() != 1)
    throw std::invalid_argument("disk margin: the sensitivity must be SISO (use robustness() for MIMO loops)");
  const PeakGain peak = hinfnorm(shifted(sensitivity, skew));
  if (std::isinf(peak.value)) return disk_margin_of(0.0, skew);
  DiskMargin m = disk_margin_of(peak.value > 0.0 ? 1.0 / peak.value : inf, skew);
  m.frequency = peak.frequency;
  return m;
}

DiskMargin diskmargin(const TransferFunction& loop, double skew) {
  // S = den / (den + num): proper whenever L is (and for some improper L too).
  const Poly closed = polyadd(loop.den(), loop.num());
  // (hinfnorm refuses an unstable S: alpha 0.)
  return diskmargin_from_sensitivity(tf2ss(make_tf_trimmed(loop.den(), closed, loop.ts())), skew);
}

}  // namespace microrov::lti
