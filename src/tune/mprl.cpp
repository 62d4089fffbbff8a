#include "microrov/tune/mprl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "microrov/lti/loop_analysis.hpp"
#include "microrov/lti/pid.hpp"

namespace microrov::tune {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<double> linspace(double lo, double hi, unsigned n) {
  std::vector<double> v(n);
  for (unsigned i = 0; i < n; ++i) v[i] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
  return v;
}
}  // namespace

std::vector<std::vector<std::pair<double, double>>> contour_lines(const std::vector<double>& xs, const std::vector<double>& ys,
                                                                  const std::vector<double>& v, double level) {
  // Segments cell by cell, then joined end to end into polylines. Cells with a non-finite corner
  // are skipped (unstable region).
  using Pt = std::pair<double, double>;
  std::vector<std::pair<Pt, Pt>> segs;
  const std::size_t nx = xs.size(), ny = ys.size();
  auto at = [&](std::size_t i, std::size_t j) { return v[i * ny + j]; };
  auto lerp = [&](std::size_t i0, std::size_t j0, std::size_t i1, std::size_t j1) {
    const double a = at(i0, j0), b = at(i1, j1), f = (level - a) / (b - a);
    return Pt{xs[i0] + f * (xs[i1] - xs[i0]), ys[j0] + f * (ys[j1] - ys[j0])};
  };
  for (std::size_t i = 0; i + 1 < nx; ++i) {
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      const double c[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      if (!std::all_of(c, c + 4, [](double x) { return std::isfinite(x); })) continue;
      const std::size_t corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
      std::vector<Pt> cross;
      for (int e = 0; e < 4; ++e) {
        const int f = (e + 1) % 4;
        if ((c[e] < level) != (c[f] < level)) cross.push_back(lerp(corner[e][0], corner[e][1], corner[f][0], corner[f][1]));
      }
      // A corner exactly on the level makes both its edges "cross" there: no segment.
      if (cross.size() == 2 && std::hypot(cross[0].first - cross[1].first, cross[0].second - cross[1].second) >
                                   1e-9 * std::hypot(xs[i + 1] - xs[i], ys[j + 1] - ys[j]))
        segs.push_back({cross[0], cross[1]});
      if (cross.size() == 4) {  // saddle: pair by the centre value
        const double centre = (c[0] + c[1] + c[2] + c[3]) / 4.0;
        if ((centre < level) == (c[0] < level)) {
          segs.push_back({cross[0], cross[3]});
          segs.push_back({cross[1], cross[2]});
        } else {
          segs.push_back({cross[0], cross[1]});
          segs.push_back({cross[2], cross[3]});
        }
      }
    }
  }
  std::vector<std::vector<Pt>> lines;
  std::vector<bool> used(segs.size(), false);
  auto same = [](const Pt& a, const Pt& b) { return std::abs(a.first - b.first) < 1e-9 && std::abs(a.second - b.second) < 1e-9; };
  for (std::size_t s = 0; s < segs.size(); ++s) {
    if (used[s]) continue;
    used[s] = true;
    std::vector<Pt> line{segs[s].first, segs[s].second};
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t k = 0; k < segs.size(); ++k) {
        if (used[k]) continue;
        if (same(segs[k].first, line.back())) line.push_back(segs[k].second);
        else if (same(segs[k].second, line.back())) line.push_back(segs[k].first);
        else if (same(segs[k].second, line.front())) line.insert(line.begin(), segs[k].first);
        else if (same(segs[k].first, line.front())) line.insert(line.begin(), segs[k].second);
        else continue;
        used[k] = true;
        grew = true;
      }
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

MprlResult mprl(const lti::TransferFunction& plant, const MprlOptions& o) {
  if (o.kp_steps < 2 || o.ki_steps < 2) throw std::invalid_argument("mprl: need at least 2 grid steps per gain");
  if (!(o.kp_lo < o.kp_hi) || !(o.ki_lo < o.ki_hi)) throw std::invalid_argument("mprl: need lo < hi for both gains");
  MprlResult r;
  r.kp_values = linspace(o.kp_lo, o.kp_hi, o.kp_steps);
  r.ki_values = linspace(o.ki_lo, o.ki_hi, o.ki_steps);
  std::vector<double> tp, ts, os;
  for (double kp : r.kp_values) {
    for (double ki : r.ki_values) {
      const lti::LoopAnalysis a = lti::analyze_loop(plant, lti::pid(kp, ki));
      GridPoint g{kp, ki, a.closed_loop_stable && a.step.ok(), nan, nan, nan, a.margins.phase_margin_deg,
                  a.margins.gain_margin_db, 1.0, -std::numeric_limits<double>::infinity()};
      for (const lti::Complex& p : a.closed_loop_poles)
        if (std::abs(p) > 0.0) g.damping = std::min(g.damping, -p.real() / std::abs(p));
      if (g.stable) {
        g.peak_time = a.step.peak_time;
        g.settling_time = a.step.settling_time;
        g.overshoot = a.step.overshoot;
        g.slack = std::min({(o.specs.max_peak_time_s - g.peak_time) / o.specs.max_peak_time_s,
                            (o.specs.max_settling_time_s - g.settling_time) / o.specs.max_settling_time_s,
                            (o.specs.max_overshoot_pct - g.overshoot) / o.specs.max_overshoot_pct});
        // Margins the user asked for count like the time specs (relative slack); the paper's
        // infinite gain margin is a property of the plant's structure, checked, not searched.
        const double gm = o.specs.min_gain_margin_db, pm = o.specs.min_phase_margin_deg;
        if (gm > 0.0 && gm < control::infinite_margin_db)
          g.slack = std::min(g.slack, std::isinf(g.gain_margin_db) ? 1.0 : (g.gain_margin_db - gm) / gm);
        if (pm > 0.0) g.slack = std::min(g.slack, (g.phase_margin_deg - pm) / pm);
      }
      tp.push_back(g.peak_time);
      ts.push_back(g.settling_time);
      os.push_back(g.overshoot);
      r.grid.push_back(g);
    }
  }
  r.contours = {{"peak_time", o.specs.max_peak_time_s, contour_lines(r.kp_values, r.ki_values, tp, o.specs.max_peak_time_s)},
                {"settling_time", o.specs.max_settling_time_s, contour_lines(r.kp_values, r.ki_values, ts, o.specs.max_settling_time_s)},
                {"overshoot", o.specs.max_overshoot_pct, contour_lines(r.kp_values, r.ki_values, os, o.specs.max_overshoot_pct)}};
  const GridPoint& best = *std::max_element(r.grid.begin(), r.grid.end(), [](const GridPoint& a, const GridPoint& b) { return a.slack < b.slack; });
  r.max_slack = best.slack;
  r.feasible = best.slack > 0.0;
  r.choice = best;
  if (r.feasible) {
    const double required = std::min(o.min_slack, 0.5 * best.slack);
    double lowest = std::numeric_limits<double>::infinity();
    for (const GridPoint& g : r.grid) {
      const double gain = g.kp / o.kp_hi + g.ki / o.ki_hi;
      if (g.slack >= required && gain < lowest) {
        lowest = gain;
        r.choice = g;
      }
    }
  }
  return r;
}

}  // namespace microrov::tune
