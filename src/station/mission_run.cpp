#include "microrov/station/mission.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "microrov/station/command_limits.hpp"
#include "microrov/station/station.hpp"

namespace microrov::station {

namespace {

// target - measured as the shorter turn, in (-pi, pi]: a heading held near pi is reported on
// either side of it (3.13 or -3.13), and both are 0.01 rad from 3.14.
double heading_error(double target_rad, double measured_rad) {
  const double e = std::remainder(target_rad - measured_rad, 2.0 * std::numbers::pi);
  return e <= -std::numbers::pi ? e + 2.0 * std::numbers::pi : e;
}

}  // namespace

MissionResult run_mission(Station& st, const Mission& m, const std::function<bool()>& stop,
                          const std::function<void(std::size_t)>& progress) {
  MissionResult r;
  bool stopped = false;
  const double t0 = st.now();
  std::optional<float> depth_sp, yaw_sp;
  std::optional<std::int16_t> surge;  // MANUAL_CONTROL x
  double next_resend = 0.0;
  // Steps the station, re-sending the setpoint and the surge every second.
  auto run_until = [&](const std::function<bool()>& done, double timeout) {
    return st.run_until([&] {
      if (stop && stop()) stopped = true;
      if (stopped) return true;
      if ((depth_sp || yaw_sp || surge) && st.now() >= next_resend) {
        if (depth_sp || yaw_sp) st.setpoint(depth_sp.value_or(std::nanf("")), yaw_sp.value_or(std::nanf("")));
        if (surge) st.manual_control(*surge);
        next_resend = st.now() + 1.0;
      }
      return done();
    }, timeout);
  };
  auto set_surge = [&](double fraction) {
    surge = static_cast<std::int16_t>(std::lround(fraction * 1000.0));
    next_resend = st.now();
    run_until([] { return true; }, 0.0);
  };
  auto wait_for = [&](double seconds) {
    const double end = st.now() + seconds;
    run_until([&] { return st.now() >= end; }, seconds + 1.0);
  };
  // Survey steps hold depth and heading: the setpoints first (the vehicle's own, when none was
  // given), so that engaging the hold does not kick.
  auto hold = [&]() -> std::string {
    const VehicleState& v = st.vehicle();
    if (v.mode() == link::Mode::depth_heading_hold) return {};
    if (!v.armed()) return "the vehicle is not armed";
    // The vehicle's own depth reads a little above 0 at the surface: held at the surface instead,
    // within the range the station sends (command_limits).
    if (!depth_sp && v.position)
      depth_sp = std::clamp(v.position->z, 0.0f, static_cast<float>(max_depth_setpoint_m()));
    if (!yaw_sp && v.attitude) yaw_sp = v.attitude->yaw;
    next_resend = st.now();
    run_until([] { return true; }, 0.0);
    if (!st.set_mode(link::Mode::depth_heading_hold)) return "the vehicle did not enter depth+heading hold";
    return {};
  };
  auto heading_rad = [](double deg) { return std::remainder(deg * std::numbers::pi / 180.0, 2.0 * std::numbers::pi); };
  auto yaw_within = [&](double target_rad, double tolerance_rad) {
    const VehicleState& v = st.vehicle();
    return v.attitude && std::abs(heading_error(target_rad, static_cast<double>(v.attitude->yaw))) <= tolerance_rad;
  };
  auto heading_within = [&](double tolerance_rad) { return yaw_sp && yaw_within(static_cast<double>(*yaw_sp), tolerance_rad); };
  auto depth_within = [&](double target, double tolerance) {
    const VehicleState& v = st.vehicle();
    return v.position && std::abs(static_cast<double>(v.position->z) - target) <= tolerance;
  };
  std::size_t legs = 0, casts = 0;
  for (const MissionStep& s : m.steps) {
    const std::string where = fmt::format("{}:{}: step '{}'", m.path, s.line, s.action);
    auto fail = [&](const std::string& why) {
      if (surge && *surge != 0) st.manual_control(0);  // a failed survey leaves no thrust on
      r.failure = where + ": " + (stopped ? std::string("stopped before its end (the dashboard's Stop, or a signal)") : why);
      r.duration_s = st.now() - t0;
      return r;
    };
    if (progress) progress(r.steps_done);
    if (s.at) run_until([&] { return st.now() - t0 >= *s.at; }, *s.at + 1.0);
    if (stopped || (stop && stop())) return fail("stopped before its end (the dashboard's Stop, or a signal)");
    const std::string& a = s.action;
    if (a == "arm" || a == "disarm") {
      if (!st.arm(a == "arm")) return fail("refused or not acknowledged (is the link up?)");
      if (!run_until([&] { return st.vehicle().armed() == (a == "arm"); }, 2.5)) return fail("the heartbeat does not show it");
    } else if (a == "mode") {
      if (!st.set_mode(s.mode)) return fail("refused or not shown by the heartbeat");
    } else if (a == "setpoint") {
      if (s.depth) depth_sp = static_cast<float>(*s.depth);
      if (s.yaw) yaw_sp = static_cast<float>(*s.yaw);
      next_resend = st.now();  // now
      run_until([] { return true; }, 0.0);
    } else if (a == "wait") {
      wait_for(s.duration_s);
    } else if (a == "wait_until") {
      auto near = [&] { return s.depth ? depth_within(*s.depth, s.tolerance) : yaw_within(*s.yaw, s.tolerance); };
      if (!run_until(near, s.timeout_s)) return fail(fmt::format("not within {} of the target after {} s", s.tolerance, s.timeout_s));
    } else if (a == "param") {
      if (!st.apply_param(s.name, s.value)) return fail(fmt::format("{} = {} not kept by the vehicle", s.name, s.value));
    } else if (a == "gains") {
      std::vector<std::pair<std::string, double>> set;
      if (s.heave_gains) set.insert(set.end(), {{"HV_KP", s.heave_gains->first}, {"HV_KI", s.heave_gains->second}});
      if (s.yaw_gains) set.insert(set.end(), {{"YAW_KP", s.yaw_gains->first}, {"YAW_KI", s.yaw_gains->second}});
      if (s.ff) set.emplace_back("HV_FF", *s.ff);
      for (const auto& [id, v] : set)
        if (!st.apply_param(id, v)) return fail(fmt::format("{} = {} not kept by the vehicle", id, v));
    } else if (a == "experiment") {
      const std::pair<const char*, double> set[] = {{"EXP_PROFILE", s.profile}, {"EXP_AXIS", s.axis},
                                                    {"EXP_AMP", s.amplitude},  {"EXP_STEP_S", s.step_s},
                                                    {"EXP_DUR_S", s.duration_s}, {"EXP_SEED", s.seed}};
      for (const auto& [id, v] : set)
        if (!st.apply_param(id, v)) return fail(fmt::format("{} = {} not kept by the vehicle", id, v));
      if (!st.set_mode(link::Mode::experiment)) return fail("the vehicle did not enter the experiment mode (armed?)");
      if (!run_until([&] { return st.vehicle().mode() != link::Mode::experiment; }, s.duration_s + 5.0))
        return fail("the experiment did not end in time");
      if (st.vehicle().mode() != link::Mode::manual) return fail("the experiment ended in another mode than manual");
    } else if (a == "save_params") {
      if (!st.save_params(s.file)) return fail("not every parameter came back");
    } else if (a == "surge") {
      set_surge(s.surge);
    } else if (a == "leg") {
      if (s.depth) depth_sp = static_cast<float>(*s.depth);
      yaw_sp = static_cast<float>(heading_rad(*s.heading_deg));
      set_surge(0.0);
      if (const std::string why = hold(); !why.empty()) return fail(why);
      ++legs;
      st.annotate(fmt::format("leg {}: turning to {} deg", legs, *s.heading_deg));
      // Surging starts once heading and depth have settled: a turn's overshoot or a dive's
      // coupling into yaw would otherwise be carried into the leg.
      double near_since = -1.0;
      auto settled = [&] {
        const bool near = heading_within(s.turn_tolerance_deg * std::numbers::pi / 180.0) &&
                          (!depth_sp || depth_within(static_cast<double>(*depth_sp), 0.05));
        if (!near) near_since = -1.0;
        else if (near_since < 0.0) near_since = st.now();
        return near && st.now() - near_since >= s.settle_s;
      };
      if (!run_until(settled, s.turn_timeout_s))
        return fail(fmt::format("heading and depth did not settle within {} deg of {} deg and 5 cm of {} m in {} s",
                                s.turn_tolerance_deg, *s.heading_deg, depth_sp.value_or(std::nanf("")), s.turn_timeout_s));
      st.annotate(fmt::format("leg {}: surge {} for {} s", legs, s.surge, s.duration_s));
      set_surge(s.surge);
      wait_for(s.duration_s);
      set_surge(0.0);
      st.annotate(fmt::format("leg {}: done", legs));
    } else if (a == "profile") {
      if (s.heading_deg) yaw_sp = static_cast<float>(heading_rad(*s.heading_deg));
      set_surge(0.0);
      if (const std::string why = hold(); !why.empty()) return fail(why);
      ++casts;
      const double dir = s.to >= s.from ? 1.0 : -1.0;
      const auto levels = static_cast<int>(std::floor(std::abs(s.to - s.from) / s.step + 1e-9)) + 1;
      for (int k = 0; k < levels; ++k) {
        const double level = s.from + dir * k * s.step;
        depth_sp = static_cast<float>(level);
        next_resend = st.now();
        st.annotate(fmt::format("profile {}: level {:.3f} m", casts, level));
        if (!run_until([&] { return depth_within(level, s.tolerance); }, s.timeout_s))
          return fail(fmt::format("not within {} m of the level {:.3f} m after {} s", s.tolerance, level, s.timeout_s));
        wait_for(s.dwell_s);
        if (stopped) break;
      }
      st.annotate(fmt::format("profile {}: done", casts));
    }
    if (stopped) return fail("stopped before its end (the dashboard's Stop, or a signal)");
    ++r.steps_done;
  }
  r.completed = true;
  r.duration_s = st.now() - t0;
  return r;
}

}  // namespace microrov::station
