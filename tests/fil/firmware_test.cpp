// End to end with the vehicle's firmware: Scenarios I and II flown by the firmware agree with
// the host-native closed loop, and the failsafes work through the emulated hardware.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "fil_test_support.hpp"
#include "microrov/control/specs.hpp"
#include "microrov/station/fil_scenario.hpp"
#include "microrov/station/fil_transport.hpp"
#include "microrov/station/station.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::fil {
namespace {

using station::FilScenarioOptions;
using station::FilScenarioResult;

const std::string firmware = MICROROV_FIL_FIRMWARE_ELF;
constexpr double duration_s = 60.0;
// The firmware's link timeout (LINK_TMO_MS's default) and the station's heartbeat period.
constexpr double link_timeout_s = 2.2;
constexpr double heartbeat_period_s = 1.0;

double rms_difference(const vehicle::Record& a, const vehicle::Record& b, const std::string& col) {
  const std::vector<double>& x = a.column(col);
  const std::vector<double>& y = b.column(col);
  const std::size_t n = std::min(x.size(), y.size());
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
  return std::sqrt(s / static_cast<double>(n));
}

// Peak time, overshoot and 2 % settling time of the true response to the setpoint step at t0
// (from `from` to `to`), judged over [t0, t1).
control::AxisPerformance step_performance(const vehicle::Record& r, const std::string& col, double t0, double t1,
                                          double from, double to) {
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& y = r.column(col);
  const double step = to - from;
  double peak = -1e300, peak_t = t0, settle_t = t0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] >= t1) continue;
    const double e = (y[i] - from) / step;
    if (e > peak) {
      peak = e;
      peak_t = t[i];
    }
    if (std::abs(e - 1.0) > 0.02) settle_t = t[i];
  }
  return {true, peak_t - t0, std::max(0.0, (peak - 1.0) * 100.0), settle_t - t0, 1e30, 90.0};
}

struct Pair {
  FilScenarioResult fil;
  vehicle::Record native{vehicle::telemetry_columns()};
};

// The controller `microrov reproduce` (seed 1) designs on the identified models, as a user
// would flash it: MPRL gains (heave meets the Section 5 specs with 10 % slack on its model, yaw
// with 1.6 %, the most any PI on the grid reaches: docs/paper-notes.md) and the heave->yaw
// feed-forward -dc(Gc)/dc(Gy), which keeps the heave loop's work from stirring the heading.
constexpr vehicle::PiGains tuned_heave{750.85, 188.51};
constexpr vehicle::PiGains tuned_yaw{147.80, 46.61};
constexpr double tuned_ff = -0.1016;

Pair fly(int scenario) {
  Pair p;
  FilScenarioOptions o;
  o.elf = firmware;
  o.scenario = scenario;
  o.heave = tuned_heave;
  o.yaw = tuned_yaw;
  o.heave_to_yaw_ff = tuned_ff;
  o.duration_s = duration_s;
  o.seed = 3;
  p.fil = station::run_fil_scenario(o);
  vehicle::ClosedLoopOptions n = vehicle::default_scenario(scenario);
  n.heave = o.heave;
  n.yaw = o.yaw;
  n.heave_to_yaw_ff = o.heave_to_yaw_ff;
  n.duration_s = duration_s;
  vehicle::Simulator sim(vehicle::default_params(), o.seed);
  p.native = vehicle::run_closed_loop(sim, vehicle::default_params(), n);
  std::printf("scenario %d: %.1f emulated s in %.1f wall s (%.1fx); control step max %llu mean %.0f cycles\n", scenario,
              p.fil.emulated_s, p.fil.wall_s, p.fil.emulated_s / p.fil.wall_s,
              static_cast<unsigned long long>(p.fil.cycles.max), p.fil.cycles.mean);
  return p;
}

// The firmware's step response (peak time, overshoot, settling) agrees with the native loop's,
// and its verdicts against the Section 5 specs agree where the native value is clear of the
// limit.
void expect_same_performance(const control::AxisPerformance& fil, const control::AxisPerformance& native,
                             const control::AxisSpecs& s, const char* what) {
  const control::AxisVerdict vf = control::check(fil, s), vn = control::check(native, s);
  std::printf("%s: FIL Tp %.2f s OS %.1f %% Ts %.2f s; native Tp %.2f s OS %.1f %% Ts %.2f s (specs %.0f s, %.0f %%, %.0f s)\n",
              what, fil.peak_time_s, fil.overshoot_pct, fil.settling_time_s, native.peak_time_s, native.overshoot_pct,
              native.settling_time_s, s.max_peak_time_s, s.max_overshoot_pct, s.max_settling_time_s);
  // Noise makes the 2 % settling time jumpy: verdicts are compared where the native value is
  // clear of the limit by more than the tolerance.
  constexpr double tol_tp = 0.5, tol_os = 5.0, tol_ts = 2.0;
  EXPECT_NEAR(fil.peak_time_s, native.peak_time_s, tol_tp) << what;
  EXPECT_NEAR(fil.overshoot_pct, native.overshoot_pct, tol_os) << what;
  EXPECT_NEAR(fil.settling_time_s, native.settling_time_s, tol_ts) << what;
  if (std::abs(native.peak_time_s - s.max_peak_time_s) > tol_tp) {
    EXPECT_EQ(vf.peak_time, vn.peak_time) << what;
  }
  if (std::abs(native.overshoot_pct - s.max_overshoot_pct) > tol_os) {
    EXPECT_EQ(vf.overshoot, vn.overshoot) << what;
  }
  if (std::abs(native.settling_time_s - s.max_settling_time_s) > tol_ts) {
    EXPECT_EQ(vf.settling_time, vn.settling_time) << what;
  }
}

TEST(FirmwareInTheLoop, ScenarioOneAgreesWithTheNativeLoop) {
  const Pair p = fly(1);
  ASSERT_EQ(p.fil.record.rows(), p.native.rows());
  const double dz = rms_difference(p.fil.record, p.native, "depth_true_m");
  const double dpsi = rms_difference(p.fil.record, p.native, "yaw_true_rad") * 180.0 / std::numbers::pi;
  std::printf("scenario 1 FIL vs native: depth RMS %.4f m, yaw RMS %.4f deg\n", dz, dpsi);
  EXPECT_LE(dz, 0.02);
  EXPECT_LE(dpsi, 1.0);
  expect_same_performance(step_performance(p.fil.record, "depth_true_m", 10.0, 35.0, 0.5, 1.0),
                          step_performance(p.native, "depth_true_m", 10.0, 35.0, 0.5, 1.0), control::heave_specs,
                          "heave step 0.5 -> 1.0 m");
  // The tuned heave loop meets all three specs on the firmware, with room.
  const control::AxisVerdict v =
      control::check(step_performance(p.fil.record, "depth_true_m", 10.0, 35.0, 0.5, 1.0), control::heave_specs);
  EXPECT_TRUE(v.peak_time && v.overshoot && v.settling_time);
  EXPECT_EQ(p.fil.resets, 0);
  EXPECT_GT(p.fil.cycles.steps, 2900u);  // 50 Hz for 60 s
}

TEST(FirmwareInTheLoop, ScenarioTwoAgreesWithTheNativeLoop) {
  const Pair p = fly(2);
  ASSERT_EQ(p.fil.record.rows(), p.native.rows());
  const double dz = rms_difference(p.fil.record, p.native, "depth_true_m");
  const double dpsi = rms_difference(p.fil.record, p.native, "yaw_true_rad") * 180.0 / std::numbers::pi;
  std::printf("scenario 2 FIL vs native: depth RMS %.4f m, yaw RMS %.4f deg\n", dz, dpsi);
  EXPECT_LE(dz, 0.02);
  EXPECT_LE(dpsi, 1.0);
  expect_same_performance(step_performance(p.fil.record, "yaw_true_rad", 10.0, 30.0, 0.0, 0.5),
                          step_performance(p.native, "yaw_true_rad", 10.0, 30.0, 0.0, 0.5), control::yaw_specs,
                          "yaw step 0 -> 0.5 rad");
  // The tuned yaw loop meets all three specs on the firmware too, at their edge: the design has
  // 1.6 % slack, and natively 5 of seeds 1-6 settle within 5 s (seed 2 at 6.9 s).
  const control::AxisVerdict v =
      control::check(step_performance(p.fil.record, "yaw_true_rad", 10.0, 30.0, 0.0, 0.5), control::yaw_specs);
  EXPECT_TRUE(v.peak_time && v.overshoot && v.settling_time);
  EXPECT_EQ(p.fil.resets, 0);
}

// A booted vehicle with the station's link up (heartbeats at 1 Hz), held still at 1 m, for the
// failsafe tests. The station is served every physics step.
struct Session {
  explicit Session(const std::vector<std::uint8_t>& eeprom = {}) : fil(options(eeprom)), gs(fil, station_options()) {
    fil.hold(true);
    run(1.0);
  }
  static station::FilTransportOptions options(const std::vector<std::uint8_t>& eeprom) {
    station::FilTransportOptions o;
    o.elf = firmware;
    o.eeprom = eeprom;
    o.start.depth_m = 1.0;
    return o;
  }
  static station::StationOptions station_options() {
    station::StationOptions o;
    o.step_s = vehicle::default_params().internal_step_s;
    return o;
  }
  // Emulated seconds with the vehicle held still.
  void run(double s) { gs.run_for(s); }
  // Sends PARAM_SET and returns the value the vehicle answers with (NaN: no answer).
  float set(const std::string& id, float v) {
    vehicle().params.erase(id);
    gs.param_set(id, v);
    run(0.3);
    const auto it = vehicle().params.find(id);
    return it == vehicle().params.end() ? std::nanf("") : it->second;
  }
  // The "flags" NAMED_VALUE_FLOAT (waits up to 3 s for the next one).
  bool flag(unsigned bit) {
    vehicle().named.erase("flags");
    for (int i = 0; i < 30 && !vehicle().named.count("flags"); ++i) run(0.1);
    const auto it = vehicle().named.find("flags");
    return it != vehicle().named.end() && (static_cast<unsigned>(it->second) & bit) != 0;
  }
  bool said(const std::string& text) const {
    for (const std::string& t : gs.vehicle().statustext)
      if (t.find(text) != std::string::npos) return true;
    return false;
  }
  station::VehicleState& vehicle() { return gs.vehicle(); }
  double now() const { return gs.now(); }
  // A frame straight onto the tether, past the station (which stays silent or range-checks).
  template <typename Msg>
  void inject(const Msg& m) {
    std::vector<std::uint8_t> b;
    test::append(b, raw, m);
    fil.send(b.data(), b.size());
  }
  bool armed() const { return gs.vehicle().heartbeat && gs.vehicle().heartbeat->armed(); }
  link::Sender raw{255, 190};
  station::FilTransport fil;
  station::Station gs;
};

bool neutral(const vehicle::Commands& c) { return c.vertical == 0.0 && c.left == 0.0 && c.right == 0.0; }

TEST(FirmwareFailsafes, HeartbeatsStopThrustersNeutralSoonAfterTheLinkTimeout) {
  Session s;
  s.gs.request_arm(true);
  s.gs.request_mode(link::Mode::manual);
  s.gs.manual_control(0, 300, 200);  // down and a yaw differential
  s.run(1.5);
  ASSERT_FALSE(neutral(s.fil.thruster_commands())) << "the sticks should drive the thrusters";
  // The last heartbeat: from here the link watchdog runs. The station sends nothing more of its
  // own, but MANUAL_CONTROL keeps streaming at 10 Hz: only HEARTBEAT keeps the link alive.
  s.gs.heartbeat();
  const double last = s.now();
  s.gs.go_silent(5.0);
  link::ManualControl sticks;
  sticks.z = 300;
  sticks.r = 200;
  sticks.target = 1;
  double neutral_at = -1.0, next_sticks = s.now();
  while (s.now() < last + 5.0) {
    if (s.now() >= next_sticks) {
      s.inject(sticks);
      next_sticks += 0.1;
    }
    s.run(0.01);
    if (neutral_at < 0.0 && neutral(s.fil.thruster_commands())) neutral_at = s.now() - last;
  }
  std::printf("thrusters neutral %.3f s after the last heartbeat\n", neutral_at);
  ASSERT_GE(neutral_at, 0.0) << "thrusters still driven 5 s after the heartbeats stopped";
  // Neutral at the first control tick past the timeout (20 ms), and within 0.3 s of the second
  // heartbeat that failed to come (one lost heartbeat is no loss).
  EXPECT_LE(neutral_at, link_timeout_s + 0.03);
  EXPECT_LE(neutral_at - 2.0 * heartbeat_period_s, 0.3);
  EXPECT_GE(neutral_at, link_timeout_s - 0.01) << "the failsafe should not trip while heartbeats are due";
  link::Mode m;
  ASSERT_TRUE(s.vehicle().heartbeat && s.vehicle().heartbeat->mode(m));
  EXPECT_EQ(m, link::Mode::disarmed);
  EXPECT_TRUE(s.said("link lost"));
  // The heartbeats return (the station's own, at 1 Hz) with the sticks still streaming: the
  // vehicle stays disarmed and neutral until it is told to arm.
  ASSERT_GE(s.now(), last + 5.0);
  for (int k = 0; k < 30; ++k) {
    s.inject(sticks);
    s.run(0.1);
    ASSERT_TRUE(neutral(s.fil.thruster_commands())) << k * 0.1 << " s after the heartbeats returned";
  }
  EXPECT_FALSE(s.armed());
  EXPECT_TRUE(s.flag(1u << 9)) << "the link is back";
  EXPECT_TRUE(s.flag(1u << 1)) << "and the link-lost bit stays until the next arming";
  s.gs.request_arm(true);
  s.run(1.2);
  EXPECT_TRUE(s.armed()) << "an arm command arms it again";
}

// One corrupted length byte in a heartbeat, with nothing else on the link: the decoder refuses
// a length longer than HEARTBEAT's at once, and gives up a shorter wrong one after the gap, so
// the heartbeats after it count and the vehicle stays armed.
TEST(FirmwareFailsafes, AFlippedLengthByteInAHeartbeatDoesNotCostTheLink) {
  Session s;
  s.gs.request_arm(true);
  s.gs.manual_control(0, 300, 200);
  s.run(1.0);
  ASSERT_TRUE(s.armed());
  ASSERT_FALSE(neutral(s.fil.thruster_commands()));
  // The station goes quiet; the heartbeats come from here, one bit of the length byte flipped in
  // every other one (9 -> 8, 11, 13, 1, 25, 41, 73, 137), at 1 Hz.
  s.gs.go_silent(1e9);
  link::Heartbeat h;
  h.type = 6;  // MAV_TYPE_GCS
  h.system_status = link::mav_state_active;
  bool stayed_armed = true;
  for (int bit = 0; bit < 8; ++bit) {
    for (int good = 0; good < 2; ++good) {
      std::vector<std::uint8_t> b;
      test::append(b, s.raw, h);
      ASSERT_EQ(b[1], 9);
      if (good == 0) b[1] = static_cast<std::uint8_t>(b[1] ^ (1u << bit));
      s.fil.send(b.data(), b.size());
      for (int k = 0; k < 10; ++k) {
        s.run(0.1);
        stayed_armed = stayed_armed && !neutral(s.fil.thruster_commands());
      }
      ASSERT_TRUE(stayed_armed) << "disarmed after the heartbeat with length bit " << bit << " flipped";
    }
  }
  EXPECT_TRUE(s.armed());
  EXPECT_FALSE(s.said("link lost"));
  EXPECT_EQ(s.fil.resets(), 0);
}

// Absurd commands straight onto the tether (past the station's own checks) are refused by the
// vehicle: an infinite or 1e30 m depth setpoint leaves the setpoint and the thrust as they were,
// DO_SET_MODE 5.5 is DENIED, and the vehicle says why.
TEST(FirmwareFailsafes, AbsurdSetpointsAndModesAreRefusedOnTheImage) {
  Session s;
  s.gs.request_arm(true);
  s.run(0.3);
  // Held still at 1 m, the depth it is asked to hold: the heave loop has next to nothing to do.
  s.inject(link::depth_yaw_target(1.0f, 0.1f, 1, 1, 0));
  s.gs.request_mode(link::Mode::depth_heading_hold);
  s.run(3.0);
  ASSERT_EQ(s.vehicle().named.count("depth_sp"), 1u);
  ASSERT_FLOAT_EQ(s.vehicle().named.at("depth_sp"), 1.0f);
  const double vertical_before = s.fil.thruster_commands().vertical;
  for (float z : {std::numeric_limits<float>::infinity(), 1e30f, -1e30f}) {
    s.inject(link::depth_yaw_target(z, 0.1f, 1, 1, 0));
    s.run(0.5);
    EXPECT_FLOAT_EQ(s.vehicle().named.at("depth_sp"), 1.0f) << z;
    EXPECT_NEAR(s.fil.thruster_commands().vertical, vertical_before, 50.0) << z << ": the vertical thruster driven by it";
  }
  EXPECT_TRUE(s.said("depth setpoint refused: range"));
  s.inject(link::depth_yaw_target(1.0f, 90.0f, 1, 1, 0));  // degrees by mistake
  s.run(0.5);
  EXPECT_FLOAT_EQ(s.vehicle().named.at("yaw_sp"), 0.1f);
  EXPECT_TRUE(s.said("yaw setpoint refused: range"));
  link::CommandLong c;
  c.command = link::mav_cmd_do_set_mode;
  c.param[0] = 1.0f;
  c.param[1] = 5.5f;
  c.target_system = 1;
  s.vehicle().ack.reset();
  s.inject(c);
  s.run(0.3);
  ASSERT_TRUE(s.vehicle().ack.has_value());
  EXPECT_EQ(s.vehicle().ack->result, link::mav_result_denied);
  link::Mode m;
  ASSERT_TRUE(s.vehicle().heartbeat && s.vehicle().heartbeat->mode(m));
  EXPECT_EQ(m, link::Mode::depth_heading_hold);
  EXPECT_EQ(s.fil.resets(), 0);
}

TEST(FirmwareFailsafes, CorruptedEepromBootsWithDefaultsAndSaysSo) {
  std::vector<std::uint8_t> saved;
  {
    // A vehicle whose EEPROM holds a changed gain.
    Session s;
    ASSERT_FLOAT_EQ(s.set("HV_KP", 450.0f), 450.0f);
    s.run(0.5);  // the EEPROM is written a byte per pass
    saved = s.fil.eeprom();
  }
  {
    Session s(saved);
    EXPECT_FALSE(s.said("defaults"));
    EXPECT_FALSE(s.flag(1u << 0));
    // An out-of-range set answers with the value kept: the one from the EEPROM.
    EXPECT_FLOAT_EQ(s.set("HV_KP", -1.0f), 450.0f);
  }
  std::mt19937 rng(7);
  std::vector<std::uint8_t> garbage(1024);
  for (std::uint8_t& b : garbage) b = static_cast<std::uint8_t>(rng());
  for (const std::vector<std::uint8_t>& image : {garbage, [&] {
         std::vector<std::uint8_t> one = saved;
         one[5] ^= 0x40;  // one bit flipped in the stored image
         return one;
       }()}) {
    Session s(image);
    EXPECT_TRUE(s.said("defaults"));
    EXPECT_TRUE(s.flag(1u << 0)) << "the defaults flag";
    // HV_KP back at its default: a rejected (out of range) set answers with the value kept.
    EXPECT_FLOAT_EQ(s.set("HV_KP", -1.0f), 400.0f);
    EXPECT_EQ(s.fil.resets(), 0);
  }
}

TEST(FirmwareFailsafes, ParamSetNanOrOutOfRangeIsRejected) {
  Session s;
  EXPECT_FLOAT_EQ(s.set("HV_KP", 420.0f), 420.0f);
  EXPECT_FLOAT_EQ(s.set("HV_KP", std::nanf("")), 420.0f);
  EXPECT_FLOAT_EQ(s.set("HV_KP", std::numeric_limits<float>::infinity()), 420.0f);
  EXPECT_FLOAT_EQ(s.set("HV_KP", -5.0f), 420.0f);
  EXPECT_FLOAT_EQ(s.set("HV_KP", 1e9f), 420.0f);
  EXPECT_FLOAT_EQ(s.set("YAW_KI", 68.0f), 68.0f);
  EXPECT_FLOAT_EQ(s.set("YAW_KI", std::nanf("")), 68.0f);
  EXPECT_TRUE(std::isnan(s.set("NO_SUCH_PARAM", 1.0f))) << "an unknown id gets no PARAM_VALUE";
  EXPECT_FLOAT_EQ(s.set("HV_KP", 430.0f), 430.0f);
}

TEST(FirmwareFailsafes, RandomBytesOnTheUartNeitherResetNorBreakTheLink) {
  Session s;
  std::mt19937 rng(11);
  for (int burst = 0; burst < 4; ++burst) {
    std::vector<std::uint8_t> noise(800);
    for (std::uint8_t& b : noise) b = static_cast<std::uint8_t>(rng());
    if (burst % 2 == 1)
      for (std::size_t i = 0; i < noise.size(); i += 37) noise[i] = link::stx;  // many false starts
    s.gs.send_raw(noise.data(), noise.size());
    s.run(0.2);
  }
  s.run(0.5);
  EXPECT_EQ(s.fil.resets(), 0);
  EXPECT_FALSE(s.said("reset: watchdog"));
  const std::uint64_t beats = s.vehicle().heartbeats;
  EXPECT_FLOAT_EQ(s.set("HV_KP", 410.0f), 410.0f) << "the link works again";
  s.gs.request_arm(true);
  s.run(1.5);
  EXPECT_GT(s.vehicle().heartbeats, beats);
  ASSERT_TRUE(s.vehicle().heartbeat.has_value());
  EXPECT_TRUE(s.vehicle().heartbeat->armed());
}

TEST(FirmwareFailsafes, StalledLoopIsResetByTheWatchdogWhichBootsDisarmedAndSaysWhy) {
  Session s;
  // Armed, a reboot is refused; disarmed, it stalls the main loop (MAV_CMD_PREFLIGHT_REBOOT_-
  // SHUTDOWN is a stall on this vehicle) and the watchdog must reset it.
  s.gs.request_arm(true);
  s.run(0.3);
  s.gs.command(link::mav_cmd_preflight_reboot_shutdown, 1.0f);
  s.run(0.5);
  ASSERT_TRUE(s.vehicle().ack.has_value());
  EXPECT_EQ(s.vehicle().ack->result, link::mav_result_temporarily_rejected);
  EXPECT_EQ(s.fil.resets(), 0);
  s.gs.request_arm(false);
  s.run(0.3);
  const double asked = s.now();
  s.gs.command(link::mav_cmd_preflight_reboot_shutdown, 1.0f);
  while (s.fil.resets() == 0 && s.now() < asked + 1.0) s.run(0.005);
  ASSERT_EQ(s.fil.resets(), 1) << "no watchdog reset within 1 s of the stall";
  const double reset_after = s.now() - asked;
  std::printf("watchdog reset %.3f s after the reboot command\n", reset_after);
  EXPECT_GE(reset_after, 0.10);  // WDTO_120MS, less the oscillator's spread
  EXPECT_LE(reset_after, 0.20);
  EXPECT_EQ(s.vehicle().ack->result, link::mav_result_accepted) << "the reply left before the stall";
  s.run(2.0);
  EXPECT_TRUE(s.said("reset: watchdog"));
  EXPECT_TRUE(s.flag(1u << 5)) << "the watchdog-reset flag";
  ASSERT_TRUE(s.vehicle().heartbeat.has_value());
  EXPECT_FALSE(s.vehicle().heartbeat->armed()) << "a reset vehicle starts disarmed";
  EXPECT_FLOAT_EQ(s.set("HV_KP", 405.0f), 405.0f) << "and talks again";
}

TEST(FirmwareTelemetry, ParamRequestReadAndServoOutputsMatchTheThrusterPins) {
  Session s;
  s.vehicle().params.clear();
  s.gs.param_request("YAW_KP");
  s.run(0.3);
  ASSERT_EQ(s.vehicle().params.count("YAW_KP"), 1u);
  EXPECT_FLOAT_EQ(s.vehicle().params.at("YAW_KP"), 270.0f);
  s.gs.request_arm(true);
  s.gs.manual_control(0, 300, 200);  // down and a yaw differential
  s.run(1.0);
  ASSERT_TRUE(s.vehicle().servo.has_value());
  const link::ServoOutputRaw& o = *s.vehicle().servo;
  const vehicle::Commands pins = s.fil.thruster_commands();  // decoded from the PWM and direction pins
  // 1500 + the command, against the pins' 8-bit duty (500/255 and 300/255 units per count).
  EXPECT_NEAR(o.servo_raw[0] - 1500.0, pins.vertical, 2.0);
  EXPECT_NEAR(o.servo_raw[1] - 1500.0, pins.left, 1.2);
  EXPECT_NEAR(o.servo_raw[2] - 1500.0, pins.right, 1.2);
  EXPECT_GT(o.servo_raw[0], 1500) << "z = 300 (below 500) is down: a positive vertical command";
  EXPECT_GT(o.servo_raw[1], 1500);
}

// An identification experiment as the station would start it: EXP_* by PARAM_SET, then
// DO_SET_MODE experiment. The vertical thruster plays the seeded PRBS (+-EXP_AMP), the rear pair
// stays neutral, the vehicle returns to manual when it ends; and the experiment's control step
// (the profile generator on top of both PIs tracking in manual) keeps within the cycle budget.
TEST(FirmwareInTheLoop, PrbsExperimentPlaysOnTheVerticalThrusterAndEnds) {
  Session s;
  for (const auto& [id, v] : {std::pair{"EXP_PROFILE", 1.0f}, {"EXP_AXIS", 0.0f}, {"EXP_AMP", 120.0f},
                              {"EXP_STEP_S", 0.2f}, {"EXP_DUR_S", 6.0f}, {"EXP_SEED", 77.0f}}) {
    ASSERT_FLOAT_EQ(s.set(id, v), v) << id;
  }
  s.gs.request_arm(true);
  s.run(0.3);
  s.fil.clear_control_step_cycles();
  s.gs.request_mode(link::Mode::experiment);
  int up = 0, down = 0, other = 0;
  const double start = s.now();
  while (s.now() < start + 5.5) {
    s.run(0.05);
    if (s.now() < start + 0.3) continue;  // the mode change reaches the vehicle
    const vehicle::Commands c = s.fil.thruster_commands();
    if (std::abs(c.vertical - 120.0) < 2.0) ++up;
    else if (std::abs(c.vertical + 120.0) < 2.0) ++down;
    else ++other;
    EXPECT_EQ(c.left, 0.0);
    EXPECT_EQ(c.right, 0.0);
  }
  const CycleStats cycles = s.fil.control_step_cycles();
  std::printf("experiment: %d up, %d down, %d other; control step max %llu mean %.0f cycles\n", up, down, other,
              static_cast<unsigned long long>(cycles.max), cycles.mean);
  EXPECT_EQ(other, 0);
  EXPECT_GT(up, 20);
  EXPECT_GT(down, 20);
  EXPECT_LE(cycles.max, 4000u);
  s.run(1.5);
  EXPECT_TRUE(s.said("experiment done"));
  link::Mode m;
  ASSERT_TRUE(s.vehicle().heartbeat && s.vehicle().heartbeat->mode(m));
  EXPECT_EQ(m, link::Mode::manual);
  EXPECT_TRUE(s.vehicle().heartbeat->armed());
}

// The turbidity sensor on ADC0, fed from the field at the vehicle's position: the firmware's
// oversampled, calibrated value matches the field within the sensor's noise; a sensor stuck at a
// rail is flagged and its number withheld.
TEST(FirmwareTelemetry, TurbidityFromTheFieldAndARailIsFlagged) {
  Session s;
  s.fil.settle(1.0, 0.0);
  s.run(3.0);  // the sensor's lag and a few oversampling windows
  const double truth = *s.fil.true_turbidity_ntu();
  ASSERT_EQ(s.vehicle().named.count("turb"), 1u) << "no turbidity in the telemetry";
  const double reported = s.vehicle().named.at("turb");
  std::printf("turbidity at %.2f m: field %.2f NTU, firmware %.2f NTU\n", s.fil.truth()->depth_m, truth, reported);
  // 16 readings of 4 mV noise: 1 mV; a count is 4.9 mV = 0.12 NTU at 25 NTU/V.
  EXPECT_NEAR(reported, truth, 0.3);
  EXPECT_FALSE(s.flag(1u << 10));
  s.fil.force_turbidity_volts(5.0);  // stuck at the supply rail
  s.run(1.0);
  s.vehicle().named.erase("turb");
  EXPECT_TRUE(s.flag(1u << 10)) << "the turbidity-rail flag";
  s.run(1.0);
  EXPECT_EQ(s.vehicle().named.count("turb"), 0u) << "a number from a sensor at its rail";
  s.fil.force_turbidity_volts(std::nullopt);
  s.run(2.0);
  EXPECT_FALSE(s.flag(1u << 10));
  EXPECT_EQ(s.vehicle().named.count("turb"), 1u);
}

// The ESC outputs (THR_MODE 1) on the real image, measured at the pins: each pulse's width and
// period timed in emulated cycles. The expected width follows from the command the vehicle
// reports (SERVO_OUTPUT_RAW: 1500 + the command, whole units) and the servo parameters.
struct ServoBench : Session {
  // Sticks, then 0.5 s for the command to reach the pins and a fresh SERVO_OUTPUT_RAW.
  void sticks(int z, int r) {
    gs.manual_control(0, static_cast<std::int16_t>(z), static_cast<std::int16_t>(r));
    run(0.5);
  }
  // The command (units) of thruster i from the telemetry.
  double command(int i) {
    EXPECT_TRUE(vehicle().servo.has_value());
    return vehicle().servo ? vehicle().servo->servo_raw[i] - 1500.0 : 0.0;
  }
  // The width a command asks for: past the dead band, scaled over the rest of the span.
  static double expected_us(double u, double full, double db, bool reverse) {
    if (reverse) u = -u;
    if (u == 0.0) return 1500.0;
    const double f = std::min(std::abs(u) / full, 1.0);
    return 1500.0 + (u > 0 ? 1.0 : -1.0) * (db + f * (400.0 - db));
  }
  // The median of five successive pulses at thruster i: a pulse whose edge waited for another
  // interrupt (the 1 kHz tick, the UART) is up to 3 us off, the median is not.
  fil::Pulse pulse(int i) {
    std::vector<double> w, p;
    std::uint64_t seen = fil.thruster_pulse(i).count;
    for (int ms = 0; w.size() < 5 && ms < 1000; ++ms) {  // 5 pulses at 50 Hz take 0.1 s
      run(0.001);
      const fil::Pulse q = fil.thruster_pulse(i);
      if (q.count == seen) continue;
      seen = q.count;
      w.push_back(q.width_us);
      p.push_back(q.period_us);
    }
    EXPECT_EQ(w.size(), 5u) << "no pulses at thruster " << i;
    fil::Pulse m = fil.thruster_pulse(i);
    if (w.size() < 5) return m;
    std::sort(w.begin(), w.end());
    std::sort(p.begin(), p.end());
    m.width_us = w[2];
    m.period_us = p[2];
    return m;
  }
};

TEST(FirmwareThrusters, ServoPulsesAtThePinsFollowTheCommandsTheDeadBandDirectionAndRate) {
  ServoBench s;
  const double full[3] = {500.0, 300.0, 300.0};
  ASSERT_FLOAT_EQ(s.set("THR_MODE", 1.0f), 1.0f);
  s.run(0.2);
  for (int i = 0; i < 3; ++i) {  // disarmed: neutral at the default 50 Hz
    EXPECT_GT(s.pulse(i).count, 5u) << i;
    EXPECT_NEAR(s.pulse(i).width_us, 1500.0, 1.0) << i;
    EXPECT_NEAR(s.pulse(i).period_us, 20000.0, 1.0) << i;
  }
  s.gs.request_arm(true);
  s.gs.request_mode(link::Mode::manual);
  s.run(0.7);
  s.sticks(0, 1000);  // full down and full yaw: vertical and left full forward, right full reverse
  ASSERT_TRUE(s.armed());
  EXPECT_NEAR(s.pulse(0).width_us, 1900.0, 1.0);
  EXPECT_NEAR(s.pulse(1).width_us, 1900.0, 1.0);
  EXPECT_NEAR(s.pulse(2).width_us, 1100.0, 1.0);
  std::printf("servo pulses at full command: %.2f %.2f %.2f us, period %.2f us\n", s.pulse(0).width_us,
              s.pulse(1).width_us, s.pulse(2).width_us, s.pulse(0).period_us);
  // Partial commands, a dead band and the right ESC reversed.
  ASSERT_FLOAT_EQ(s.set("SRV_DB_US", 30.0f), 30.0f);
  ASSERT_FLOAT_EQ(s.set("SRV_REV_R", 1.0f), 1.0f);
  s.sticks(300, 200);
  for (int i = 0; i < 3; ++i) {
    const double u = s.command(i);
    EXPECT_NE(u, 0.0) << i;
    // 1 unit of telemetry rounding (0.8 us on the vertical, 1.3 on a rear) and 0.5 us counts.
    EXPECT_NEAR(s.pulse(i).width_us, ServoBench::expected_us(u, full[i], 30.0, i == 2), 2.0) << i;
  }
  EXPECT_GT(s.pulse(2).width_us, 1500.0) << "reversed: the right thruster's negative command is a forward pulse";
  s.sticks(498, 0);  // 2 units down: just past the dead band, rear neutral exactly
  EXPECT_NEAR(s.pulse(0).width_us, 1500.0 + 30.0 + 2.0 / 500.0 * 370.0, 1.0);
  EXPECT_NEAR(s.pulse(1).width_us, 1500.0, 1.0);
  EXPECT_NEAR(s.pulse(2).width_us, 1500.0, 1.0);
  // The fastest rate: 400 Hz, a 2500 us period, full pulses still whole.
  ASSERT_FLOAT_EQ(s.set("SRV_RATE_HZ", 400.0f), 400.0f);
  s.sticks(1000, -1000);  // full up, full yaw the other way
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.pulse(i).period_us, 2500.0, 1.0) << i;
  EXPECT_NEAR(s.pulse(0).width_us, 1100.0, 1.0);
  EXPECT_NEAR(s.pulse(1).width_us, 1100.0, 1.0);
  EXPECT_NEAR(s.pulse(2).width_us, 1100.0, 1.0) << "reversed: full forward asked, full reverse given";
  // Back to the H-bridges: PWM and direction pins again.
  ASSERT_FLOAT_EQ(s.set("THR_MODE", 0.0f), 0.0f);
  s.sticks(300, 200);
  const vehicle::Commands pins = s.fil.thruster_commands();
  EXPECT_NEAR(pins.vertical, s.command(0), 2.0);
  EXPECT_NEAR(pins.left, s.command(1), 1.2);
  EXPECT_NEAR(pins.right, s.command(2), 1.2);
  EXPECT_GT(pins.vertical, 0.0);
}
}  // namespace
}  // namespace microrov::fil
