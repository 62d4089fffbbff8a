#include "microrov/vehicle/scenario_metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace microrov::vehicle {

namespace {

Effort effort(const std::vector<double>& u) {
  Effort e;
  double sum = 0.0;
  for (double v : u) {
    sum += (v - u.front()) * (v - u.front());
    e.peak = std::max(e.peak, std::abs(v));
  }
  e.rms = std::sqrt(sum / static_cast<double>(u.size()));
  return e;
}

}  // namespace

Tracking tracking(const std::vector<double>& truth, const std::vector<double>& sp) {
  Tracking t;
  double sum = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double e = truth[k] - sp[k];
    if (!std::isfinite(e)) throw std::invalid_argument("scenario_metrics: the record has no setpoint at sample " + std::to_string(k));
    sum += e * e;
    t.peak = std::max(t.peak, std::abs(e));
  }
  t.rms = std::sqrt(sum / static_cast<double>(truth.size()));
  return t;
}

ScenarioMetrics scenario_metrics(const Record& r, const VehicleParams& p) {
  if (r.rows() < 2) throw std::invalid_argument("scenario_metrics: the record has fewer than two rows");
  const std::vector<double>& t = r.column("t");
  const double dt = t[1] - t[0];
  ScenarioMetrics m;
  m.duration_s = t.back() - t.front();
  m.depth_m = tracking(r.column("depth_true_m"), r.column("depth_sp_m"));
  m.yaw_rad = tracking(r.column("yaw_true_rad"), r.column("yaw_sp_rad"));
  const std::vector<double>& uh = r.column("u_heave");
  const std::vector<double>& uy = r.column("u_yaw");
  m.u_heave = effort(uh);
  m.u_yaw = effort(uy);
  // A command counts as saturated within a part in 1e9 of its limit (the controller clamps exactly).
  const double vmax = p.vertical.max_command_units * (1.0 - 1e-9), rmax = p.rear.max_command_units * (1.0 - 1e-9);
  for (std::size_t k = 0; k < uh.size(); ++k) {
    const bool v = std::abs(uh[k]) >= vmax, h = std::abs(uy[k]) >= rmax;
    if (v) m.saturated_vertical_s += dt;
    if (h) m.saturated_rear_s += dt;
    if (v || h) m.saturated_s += dt;
  }
  return m;
}

}  // namespace microrov::vehicle
