#include "microrov/vehicle/scenario.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "microrov/control/mimo_controller.hpp"
#include "microrov/vehicle/dynamics.hpp"

namespace microrov::vehicle {

namespace {
constexpr double na = std::numeric_limits<double>::quiet_NaN();

// One telemetry row (telemetry_columns()), built on the stack: a run appends thousands.
std::array<double, 15> row(double t, const Measurement& m, double depth_sp, double yaw_sp, double u_heave, double u_yaw,
                           const Truth& tr) {
  return {t, m.depth_m, m.yaw_rad, depth_sp, yaw_sp, u_heave, u_yaw, m.yaw_rate_rad_s, tr.depth_m, tr.yaw_rad,
          tr.heave_velocity_m_s, tr.yaw_rate_rad_s, tr.thrust_vertical_n, tr.thrust_left_n, tr.thrust_right_n};
}

std::size_t control_steps(double duration_s, double period) {
  return static_cast<std::size_t>(std::floor(duration_s / period + 1e-9)) + 1;
}
}  // namespace

double SetpointSchedule::at(double t) const {
  double v = values.empty() ? 0.0 : values.front();
  for (std::size_t i = 0; i < times_s.size() && i < values.size(); ++i)
    if (t + 1e-9 >= times_s[i]) v = values[i];
  return v;
}

ClosedLoopOptions default_scenario(int scenario) {
  ClosedLoopOptions o;
  o.scenario = scenario;
  if (scenario == 1) {
    o.depth = {{0, 10, 35, 60, 85}, {0.5, 1.0, 1.5, 1.0, 0.5}};
    o.yaw_sp = {{0}, {0.0}};
    o.duration_s = 110;
  } else if (scenario == 2) {
    o.depth = {{0}, {1.0}};
    o.yaw_sp = {{0, 10, 30, 50, 70}, {0.0, 0.5, 1.0, 0.5, 0.0}};
    o.duration_s = 90;
  } else {
    throw std::invalid_argument("scenario must be 1 or 2");
  }
  return o;
}

OpenLoopOptions default_open_loop(Axis axis, std::uint64_t seed) {
  OpenLoopOptions o;
  o.axis = axis;
  o.depth_m = 1.0;
  o.excitation.seed = seed;
  o.excitation.duration_s = 150.0;
  o.excitation.amplitude = axis == Axis::heave ? 40.0 : 20.0;
  o.excitation.step_grid_s = 0.1;
  return o;
}

Record run_open_loop(Plant& plant, const VehicleParams& p, const OpenLoopOptions& opt) {
  const double period = 1.0 / p.control_rate_hz;
  excitation::MultistepOptions ex = opt.excitation;
  ex.ts = period;
  const std::vector<double> u = excitation::multistep(ex);
  const Commands hold = plant.settle(opt.depth_m, std::nullopt);
  Record rec(telemetry_columns());
  rec.reserve(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double u_heave = hold.vertical + (opt.axis == Axis::heave ? u[k] : 0.0);
    const double u_yaw = opt.axis == Axis::yaw ? u[k] : 0.0;
    plant.set_commands(mix(u_heave, u_yaw));
    rec.add_row(row(plant.time(), plant.measure(), na, na, u_heave, u_yaw, plant.truth()));
    if (k + 1 < u.size()) plant.advance(period);
  }
  rec.metadata() = {{"experiment", "open-loop"},
                    {"axis", opt.axis == Axis::heave ? "heave" : "yaw"},
                    {"depth_m", opt.depth_m},
                    {"trim_u_heave", hold.vertical},
                    {"excitation", {{"amplitude", ex.amplitude}, {"offset", ex.offset}, {"min_hold_s", ex.min_hold_s},
                                    {"max_hold_s", ex.max_hold_s}, {"seed", ex.seed}, {"duration_s", ex.duration_s},
                                    {"step_grid_s", ex.step_grid_s}}}};
  return rec;
}

Record run_closed_loop(Plant& plant, const VehicleParams& p, const ClosedLoopOptions& opt_in) {
  const ClosedLoopOptions defaults = default_scenario(opt_in.scenario);
  ClosedLoopOptions opt = opt_in;
  if (opt.depth.values.empty()) opt.depth = defaults.depth;
  if (opt.yaw_sp.values.empty()) opt.yaw_sp = defaults.yaw_sp;
  if (opt.duration_s <= 0.0) opt.duration_s = defaults.duration_s;
  const double period = 1.0 / p.control_rate_hz;

  // Start where the loops would have settled: integrators preloaded with the trim commands.
  const Commands hold = plant.settle(opt.depth.at(0.0), opt.yaw_sp.at(0.0));
  control::MimoConfig<double> mc;
  mc.heave.kp = opt.heave.kp;
  mc.heave.ki = opt.heave.ki;
  mc.heave.ts = period;
  mc.heave.out_min = -p.vertical.max_command_units;
  mc.heave.out_max = p.vertical.max_command_units;
  mc.yaw = mc.heave;
  mc.yaw.kp = opt.yaw.kp;
  mc.yaw.ki = opt.yaw.ki;
  mc.yaw.out_min = -p.rear.max_command_units;
  mc.yaw.out_max = p.rear.max_command_units;
  mc.vertical_limit = p.vertical.max_command_units;
  mc.rear_limit = p.rear.max_command_units;
  mc.heave_to_yaw_ff = opt.heave_to_yaw_ff;
  control::MimoController<double> controller(mc);
  controller.heave().reset(hold.vertical);
  // The feed-forward already supplies its share of the trim differential command.
  controller.yaw().reset((hold.left - hold.right) / 2.0 - opt.heave_to_yaw_ff * hold.vertical);

  Record rec(telemetry_columns());
  const std::size_t n = control_steps(opt.duration_s, period);
  rec.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = plant.time();
    const Measurement m = plant.measure();
    const double z_sp = opt.depth.at(t), psi_sp = opt.yaw_sp.at(t);
    const control::ThrusterCommands<double> c = controller.update(z_sp, m.depth_m, psi_sp, m.yaw_rad);
    plant.set_commands({c.vertical, c.left, c.right});
    rec.add_row(row(t, m, z_sp, psi_sp, c.vertical, (c.left - c.right) / 2.0, plant.truth()));
    if (k + 1 < n) plant.advance(period);
  }
  rec.metadata() = {{"experiment", "scenario"},
                    {"scenario", opt.scenario},
                    {"heave_pi", {{"kp", opt.heave.kp}, {"ki", opt.heave.ki}}},
                    {"yaw_pi", {{"kp", opt.yaw.kp}, {"ki", opt.yaw.ki}}},
                    {"heave_to_yaw_ff", opt.heave_to_yaw_ff},
                    {"depth_schedule", {{"t", opt.depth.times_s}, {"value", opt.depth.values}}},
                    {"yaw_schedule", {{"t", opt.yaw_sp.times_s}, {"value", opt.yaw_sp.values}}},
                    {"duration_s", opt.duration_s}};
  return rec;
}

}  // namespace microrov::vehicle
