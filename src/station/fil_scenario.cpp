#include "microrov/station/fil_scenario.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "microrov/station/fil_transport.hpp"
#include "microrov/station/station.hpp"
#include "microrov/vehicle/config.hpp"

namespace microrov::station {

namespace {

constexpr double na = std::numeric_limits<double>::quiet_NaN();

// The vehicle's last STATUSTEXT, for error messages.
std::string last_words(const Station& st) {
  const std::vector<std::string>& said = st.vehicle().statustext;
  return said.empty() ? std::string() : " (its last STATUSTEXT: '" + said.back() + "')";
}

}  // namespace

FilScenarioResult run_fil_scenario(const FilScenarioOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const vehicle::ClosedLoopOptions sc = vehicle::default_scenario(opt.scenario);
  const double duration = opt.duration_s > 0.0 ? opt.duration_s : sc.duration_s;
  const vehicle::VehicleParams p = vehicle::default_params();
  const double z0 = sc.depth.at(0.0), psi0 = sc.yaw_sp.at(0.0);
  FilTransportOptions fo;
  fo.elf = opt.elf;
  fo.params = p;
  fo.start = {opt.seed, z0, psi0};
  FilTransport fil(fo);
  // The station is served every physics step, as the firmware's UART sees the bytes.
  StationOptions so;
  so.step_s = p.internal_step_s;
  so.model = p;
  Station st(fil, so);
  // The vehicle waits where the scenario starts, at rest: the commands that hold it there.
  const vehicle::Commands trim = fil.settle(z0, psi0);

  // Link set-up with the vehicle held at its starting point.
  fil.hold(true);
  if (!st.run_until([&] { return st.vehicle().heartbeat.has_value(); }, 5.0))
    throw std::runtime_error(opt.elf + ": no HEARTBEAT from the firmware within 5 s of boot");
  const std::pair<const char*, double> gains[] = {
      {"HV_KP", opt.heave.kp}, {"HV_KI", opt.heave.ki}, {"YAW_KP", opt.yaw.kp}, {"YAW_KI", opt.yaw.ki},
      {"HV_FF", opt.heave_to_yaw_ff}};
  for (const auto& [id, value] : gains) {
    if (!st.apply_param(id, value))
      throw std::runtime_error(opt.elf + ": PARAM_SET " + id + " was not confirmed by PARAM_VALUE");
  }
  // As a pilot would: arm in manual and hold the vehicle where it floats still with the sticks
  // (the trim commands), then engage depth+heading hold. The firmware's loops track the sticks
  // in manual, so the hold starts from the trim as the native loop's preloaded integrators do.
  const double trim_heave = trim.vertical, trim_yaw = (trim.left - trim.right) / 2.0;
  const auto stick_z = static_cast<std::int16_t>(std::lround(500.0 - trim_heave * 500.0 / p.vertical.max_command_units));
  const auto stick_r = static_cast<std::int16_t>(std::lround(trim_yaw * 1000.0 / p.rear.max_command_units));
  if (!st.arm(true) || !st.set_mode(link::Mode::manual))
    throw std::runtime_error(opt.elf + ": the firmware did not arm in manual mode" + last_words(st));
  // The setpoint goes first: the loops track the sticks against it, so that engaging the hold
  // does not kick the output by KP times a setpoint change.
  st.setpoint(static_cast<float>(z0), static_cast<float>(psi0));
  for (int i = 0; i < 5; ++i) {  // 0.5 s of sticks at 10 Hz
    st.manual_control(0, stick_z, stick_r);
    st.run_for(0.1);
  }
  if (!st.set_mode(link::Mode::depth_heading_hold))
    throw std::runtime_error(opt.elf + ": the firmware did not enter depth+heading mode" + last_words(st));

  // The experiment: the vehicle starts at rest where the scenario begins, its clock at 0.
  fil.hold(false);
  fil.settle(z0, psi0);
  fil.clear_control_step_cycles();
  const double period = 1.0 / p.control_rate_hz;
  const auto steps_per_row = static_cast<long long>(std::llround(period / p.internal_step_s));
  const auto rows = static_cast<long long>(std::floor(duration / period + 1e-9)) + 1;
  const double link0 = st.now();
  double last_z = na, last_psi = na, next_sp = 0.0;
  FilScenarioResult res;
  for (long long k = 0; k < rows; ++k) {
    const double t = static_cast<double>(k * steps_per_row) * p.internal_step_s;  // the simulator's clock
    const double z_sp = sc.depth.at(t), psi_sp = sc.yaw_sp.at(t);
    if (z_sp != last_z || psi_sp != last_psi || t >= next_sp) {
      st.setpoint(static_cast<float>(z_sp), static_cast<float>(psi_sp));
      last_z = z_sp;
      last_psi = psi_sp;
      next_sp = t + 1.0;
    }
    const vehicle::Measurement m = fil.measurement();
    const vehicle::Truth tr = *fil.truth();
    const vehicle::Commands u = fil.thruster_commands();
    // What the vehicle says it measured, when it has said so; else the sensors' samples.
    const VehicleState& v = st.vehicle();
    const double z = v.position ? static_cast<double>(v.position->z) : m.depth_m;
    const double psi = v.attitude ? static_cast<double>(v.attitude->yaw) : m.yaw_rad;
    res.record.add_row({t, z, psi, z_sp, psi_sp, u.vertical, (u.left - u.right) / 2.0, m.yaw_rate_rad_s, tr.depth_m,
                        tr.yaw_rad, tr.heave_velocity_m_s, tr.yaw_rate_rad_s, tr.thrust_vertical_n, tr.thrust_left_n,
                        tr.thrust_right_n});
    if (k + 1 == rows) break;
    for (long long i = 0; i < steps_per_row; ++i) st.step();
  }
  res.cycles = fil.control_step_cycles();
  res.emulated_s = st.now() - link0;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.resets = fil.resets();
  res.statustext = st.vehicle().statustext;
  res.record.metadata() = {{"experiment", "scenario"},
                           {"scenario", opt.scenario},
                           {"heave_pi", {{"kp", opt.heave.kp}, {"ki", opt.heave.ki}}},
                           {"yaw_pi", {{"kp", opt.yaw.kp}, {"ki", opt.yaw.ki}}},
                           {"depth_schedule", {{"t", sc.depth.times_s}, {"value", sc.depth.values}}},
                           {"yaw_schedule", {{"t", sc.yaw_sp.times_s}, {"value", sc.yaw_sp.values}}},
                           {"duration_s", duration},
                           {"seed", opt.seed},
                           {"firmware", opt.elf},
                           {"measured_columns", "depth_m and yaw_rad as the firmware reports them (LOCAL_POSITION_NED, ATTITUDE)"},
                           {"command_columns", "u_heave and u_yaw decoded from the PWM outputs"}};
  return res;
}

}  // namespace microrov::station
