#include "microrov/tune/cost.hpp"

#include <algorithm>
#include <stdexcept>

#include "microrov/lti/step_info.hpp"

namespace microrov::tune {

Cost parse_cost(const std::string& name) {
  if (name == "itae") return Cost::itae;
  if (name == "iae") return Cost::iae;
  if (name == "ise") return Cost::ise;
  if (name == "itse") return Cost::itse;
  if (name == "engineered") return Cost::engineered;
  throw std::invalid_argument("unknown cost '" + name + "' (use engineered, itae, iae, ise or itse)");
}

const char* to_string(Cost c) {
  switch (c) {
    case Cost::itae: return "itae";
    case Cost::iae: return "iae";
    case Cost::ise: return "ise";
    case Cost::itse: return "itse";
    case Cost::engineered: return "engineered";
  }
  return "?";
}

namespace {
double violation(double value, double limit) {
  if (!(limit > 0.0) || std::isinf(limit)) return 0.0;
  const double r = std::max(0.0, (value - limit) / limit);
  return r * r;
}
}  // namespace

EngineeredTerms engineered_terms(const EngineeredCost& c, double kp, double itae, const std::vector<double>& t,
                                 const std::vector<double>& y, const std::vector<double>& u) {
  EngineeredTerms r;
  r.itae = itae;
  if (t.size() < 2 || y.size() != t.size() || u.size() != t.size()) throw std::invalid_argument("engineered_terms: need t, y, u of one length >= 2");
  const double horizon = t.back();
  const double dt = t[1] - t[0];
  if (std::isfinite(c.command_limit) && c.command_limit > 0.0) {
    const double rel = kp * c.noise_std / c.command_limit;
    r.noise = c.noise_weight * rel * rel;
  }
  const double u_final = u.back();
  double effort = 0.0, peak_u = 0.0;
  for (double v : u) {
    effort += (v - u_final) * (v - u_final);
    peak_u = std::max(peak_u, std::abs(v));
  }
  r.effort = std::isfinite(c.command_limit) ? c.effort_weight * effort * dt : 0.0;
  r.peak_command = peak_u;
  r.saturated = std::isfinite(c.command_limit) && peak_u >= 1.0 - 1e-12;
  // The step's characteristics on the samples (final value 1: a PI loop has no steady error).
  const lti::StepInfo si = lti::step_info(t, y, 1.0);
  const auto largest = std::max_element(y.begin(), y.end());
  const double t_largest = t[static_cast<std::size_t>(largest - y.begin())];
  r.peak_time_s = si.ok() && std::isfinite(si.peak_time) ? si.peak_time : t_largest;
  r.overshoot_pct = si.ok() ? si.overshoot : std::max(0.0, (*largest - 1.0) * 100.0);
  // Settled only if the last samples are inside the band: otherwise the horizon.
  const bool settled_at_end = std::abs(y.back() - 1.0) <= 0.02;
  r.settling_time_s = si.ok() && settled_at_end && std::isfinite(si.settling_time) ? si.settling_time : horizon;
  r.specs = c.spec_weight * (violation(r.peak_time_s, c.specs.max_peak_time_s) + violation(r.overshoot_pct, c.specs.max_overshoot_pct) +
                             violation(r.settling_time_s, c.specs.max_settling_time_s));
  return r;
}

}  // namespace microrov::tune
