#include "microrov/fil/scenario.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "microrov/fil/ground_station.hpp"
#include "microrov/fil/rig.hpp"
#include "microrov/vehicle/config.hpp"

namespace microrov::fil {

namespace {

constexpr double na = std::numeric_limits<double>::quiet_NaN();

std::uint32_t ms_of(double s) { return static_cast<std::uint32_t>(std::llround(s * 1000.0)); }

// Steps the held rig (heartbeats at 1 Hz) until done() or the timeout; false on timeout.
template <typename Done>
bool hold_until(Rig& rig, GroundStation& gs, double& next_heartbeat, double timeout_s, Done done) {
  const double end = rig.emulator().seconds() + timeout_s;
  while (rig.emulator().seconds() < end) {
    if (rig.emulator().seconds() >= next_heartbeat) {
      gs.heartbeat();
      next_heartbeat += 1.0;
    }
    rig.hold();
    gs.poll();
    if (done()) return true;
  }
  return false;
}

// The vehicle's last STATUSTEXT, for error messages.
std::string last_words(const GroundStation& gs) {
  return gs.view().statustext.empty() ? std::string() : " (its last STATUSTEXT: '" + gs.view().statustext.back() + "')";
}

bool same_float(float a, float b) { return std::abs(a - b) <= 1e-6f * std::max(1.0f, std::abs(b)); }

}  // namespace

std::string default_firmware_elf() { return MICROROV_DEFAULT_FIRMWARE_ELF; }

FilScenarioResult run_fil_scenario(const FilScenarioOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const vehicle::ClosedLoopOptions sc = vehicle::default_scenario(opt.scenario);
  const double duration = opt.duration_s > 0.0 ? opt.duration_s : sc.duration_s;
  RigOptions ro;
  ro.elf = opt.elf;
  ro.seed = opt.seed;
  Rig rig(ro);
  GroundStation gs(rig.uart());
  const vehicle::VehicleParams& p = rig.params();
  // The vehicle waits where the scenario starts, at rest: the commands that hold it there.
  const vehicle::Commands trim = rig.simulator().settle(sc.depth.at(0.0), sc.yaw_sp.at(0.0));

  // Link set-up with the vehicle held at its starting point.
  double next_hb = 0.0;
  if (!hold_until(rig, gs, next_hb, 5.0, [&] { return gs.view().heartbeats > 0; }))
    throw std::runtime_error(opt.elf + ": no HEARTBEAT from the firmware within 5 s of boot");
  const std::pair<const char*, double> gains[] = {
      {"HV_KP", opt.heave.kp}, {"HV_KI", opt.heave.ki}, {"YAW_KP", opt.yaw.kp}, {"YAW_KI", opt.yaw.ki},
      {"HV_FF", opt.heave_to_yaw_ff}};
  for (const auto& [id, value] : gains) {
    const float v = static_cast<float>(value);
    bool ok = false;
    for (int attempt = 0; attempt < 3 && !ok; ++attempt) {
      gs.view().params.erase(id);
      gs.param_set(id, v);
      ok = hold_until(rig, gs, next_hb, 0.5, [&] {
        const auto it = gs.view().params.find(id);
        return it != gs.view().params.end() && same_float(it->second, v);
      });
    }
    if (!ok) throw std::runtime_error(opt.elf + ": PARAM_SET " + id + " was not confirmed by PARAM_VALUE");
  }
  auto mode_is = [&](link::Mode m) {
    link::Mode cur;
    return gs.view().heartbeat && gs.view().heartbeat->mode(cur) && cur == m && gs.view().heartbeat->armed();
  };
  // As a pilot would: arm in manual and hold the vehicle where it floats still with the sticks
  // (the trim commands), then engage depth+heading hold. The firmware's loops track the sticks
  // in manual, so the hold starts from the trim as the native loop's preloaded integrators do.
  const double trim_heave = trim.vertical, trim_yaw = (trim.left - trim.right) / 2.0;
  const auto stick_z = static_cast<std::int16_t>(std::lround(500.0 - trim_heave * 500.0 / p.vertical.max_command_units));
  const auto stick_r = static_cast<std::int16_t>(std::lround(trim_yaw * 1000.0 / p.rear.max_command_units));
  bool ready = false;
  for (int attempt = 0; attempt < 3 && !ready; ++attempt) {
    gs.arm(true);
    gs.set_mode(link::Mode::manual);
    ready = hold_until(rig, gs, next_hb, 1.5, [&] { return mode_is(link::Mode::manual); });
  }
  if (!ready) throw std::runtime_error(opt.elf + ": the firmware did not arm in manual mode" + last_words(gs));
  // The setpoint goes first: the loops track the sticks against it, so that engaging the hold
  // does not kick the output by KP times a setpoint change.
  gs.setpoint(static_cast<float>(sc.depth.at(0.0)), static_cast<float>(sc.yaw_sp.at(0.0)), 0);
  double next_stick = 0.0;
  hold_until(rig, gs, next_hb, 0.5, [&] {
    if (rig.emulator().seconds() >= next_stick) {
      gs.manual(stick_z, stick_r);
      next_stick = rig.emulator().seconds() + 0.1;
    }
    return false;
  });
  ready = false;
  for (int attempt = 0; attempt < 3 && !ready; ++attempt) {
    gs.set_mode(link::Mode::depth_heading_hold);
    // The mode shows in the next HEARTBEAT (1 Hz).
    ready = hold_until(rig, gs, next_hb, 1.5, [&] { return mode_is(link::Mode::depth_heading_hold); });
  }
  if (!ready) throw std::runtime_error(opt.elf + ": the firmware did not enter depth+heading mode" + last_words(gs));

  // The experiment: the vehicle starts at rest where the scenario begins.
  rig.settle(sc.depth.at(0.0), sc.yaw_sp.at(0.0));
  rig.cycles().clear();
  const double period = 1.0 / p.control_rate_hz;
  const auto steps_per_row = static_cast<long long>(std::llround(period / rig.physics_step_s()));
  const auto rows = static_cast<long long>(std::floor(duration / period + 1e-9)) + 1;
  const double emu0 = rig.emulator().seconds();
  double last_z = na, last_psi = na, next_sp = 0.0;
  FilScenarioResult res;
  for (long long k = 0; k < rows; ++k) {
    const double t = rig.simulator().time();
    const double z_sp = sc.depth.at(t), psi_sp = sc.yaw_sp.at(t);
    if (z_sp != last_z || psi_sp != last_psi || t >= next_sp) {
      gs.setpoint(static_cast<float>(z_sp), static_cast<float>(psi_sp), ms_of(t));
      last_z = z_sp;
      last_psi = psi_sp;
      next_sp = t + 1.0;
    }
    gs.poll();
    const vehicle::Measurement m = rig.simulator().measure();
    const vehicle::Truth tr = rig.simulator().truth();
    const vehicle::Commands u = rig.outputs().commands();
    // What the vehicle says it measured, when it has said so; else the sensors' samples.
    const double z = gs.view().position ? static_cast<double>(gs.view().position->z) : m.depth_m;
    const double psi = gs.view().attitude ? static_cast<double>(gs.view().attitude->yaw) : m.yaw_rad;
    res.record.add_row({t, z, psi, z_sp, psi_sp, u.vertical, (u.left - u.right) / 2.0, m.yaw_rate_rad_s, tr.depth_m,
                        tr.yaw_rad, tr.heave_velocity_m_s, tr.yaw_rate_rad_s, tr.thrust_vertical_n, tr.thrust_left_n,
                        tr.thrust_right_n});
    if (k + 1 == rows) break;
    for (long long i = 0; i < steps_per_row; ++i) {
      if (rig.emulator().seconds() >= next_hb) {
        gs.heartbeat();
        next_hb += 1.0;
      }
      rig.step();
    }
  }
  gs.poll();
  res.cycles = rig.cycles().stats();
  res.emulated_s = rig.emulator().seconds() - emu0;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.resets = rig.emulator().resets();
  res.statustext = gs.view().statustext;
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

}  // namespace microrov::fil
