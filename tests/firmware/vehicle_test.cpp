// The vehicle logic driven as the firmware drives it, with fake time and sensors: commands,
// parameters, failsafes, telemetry, and the control step against control::MimoController<float>.
#include "logic/vehicle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "microrov/link/decoder.hpp"

namespace fw = microrov::fw;
namespace mlink = microrov::link;
namespace control = microrov::control;
using microrov::link::Mode;

namespace {

std::vector<uint8_t> g_tx;  // bytes the vehicle sent
void capture(const uint8_t* data, uint16_t n) { g_tx.insert(g_tx.end(), data, data + n); }

struct Seen {
  std::vector<mlink::Heartbeat> heartbeats;
  std::vector<mlink::CommandAck> acks;
  std::vector<mlink::ParamValue> params;
  std::vector<std::string> texts;
  std::vector<float> flags;
  std::vector<float> reset;
  std::vector<float> u_heave;
  std::vector<mlink::Attitude> attitude;
  std::vector<mlink::LocalPositionNed> position;
  std::vector<mlink::ServoOutputRaw> servo;
};

class Rig {
 public:
  explicit Rig(const uint8_t* eeprom = nullptr, uint8_t reset_cause = fw::reset_power) {
    g_tx.clear();
    if (eeprom) v.params().load(eeprom);
    v.begin(&capture, reset_cause);
  }

  // One control period: sensors, the step, telemetry; then the clock moves on.
  fw::Thrust tick() {
    if (depth_ok_sensor) {
      v.depth_sample(true, reading(depth_m), 5000000, 6800000);
    } else {
      v.depth_sample(false, fw::ms5837::Reading{0, 0}, 0, 0);
    }
    v.gyro_sample(gyro_ok_sensor, gyro_raw);
    const fw::Thrust u = v.step(now);
    v.send_telemetry(now);
    now += v.loop_period_ms();
    return u;
  }
  void run(uint32_t ms, bool heartbeats = true) {
    const uint32_t end = now + ms;
    while (now < end) {
      if (heartbeats && now >= next_hb) {
        heartbeat();
        next_hb = now + 1000;
      }
      tick();
    }
  }

  template <typename Msg>
  void send(const Msg& m) {
    uint8_t buf[mlink::frame_capacity<Msg>()];
    const uint16_t n = gcs.encode(buf, m);
    mlink::Decoder d;
    d.push(buf, n, [&](const mlink::Frame& f) { v.on_frame(f, now); });
  }
  void heartbeat() {
    mlink::Heartbeat h;
    h.type = 6;  // MAV_TYPE_GCS
    send(h);
  }
  void command(uint16_t cmd, float p1 = 0.0f, float p2 = 0.0f) {
    mlink::CommandLong c;
    c.command = cmd;
    c.param[0] = p1;
    c.param[1] = p2;
    c.target_system = 1;
    send(c);
  }
  void arm(bool on) { command(mlink::mav_cmd_component_arm_disarm, on ? 1.0f : 0.0f); }
  void mode(Mode m) { command(mlink::mav_cmd_do_set_mode, 1.0f, static_cast<float>(m)); }
  void param_set(const char* id, float value) {
    mlink::ParamSet s;
    mlink::set_text(s.param_id, id);
    s.param_value = value;
    s.target_system = 1;
    send(s);
  }
  void param_read(const char* id, int16_t index = -1) {
    mlink::ParamRequestRead q;
    mlink::set_text(q.param_id, id);
    q.param_index = index;
    q.target_system = 1;
    send(q);
  }
  void setpoint(float depth, float yaw) { send(mlink::depth_yaw_target(depth, yaw, 1, 1, now)); }

  // Everything the vehicle sent since the last call.
  Seen seen() {
    Seen s;
    mlink::Decoder d;
    d.push(g_tx.data(), g_tx.size(), [&](const mlink::Frame& f) {
      switch (f.msgid()) {
        case mlink::Heartbeat::id: { mlink::Heartbeat m; mlink::decode(f, m); s.heartbeats.push_back(m); break; }
        case mlink::CommandAck::id: { mlink::CommandAck m; mlink::decode(f, m); s.acks.push_back(m); break; }
        case mlink::ParamValue::id: { mlink::ParamValue m; mlink::decode(f, m); s.params.push_back(m); break; }
        case mlink::Statustext::id: {
          mlink::Statustext m;
          mlink::decode(f, m);
          char t[51];
          mlink::copy_text(t, sizeof t, m.text);
          s.texts.push_back(t);
          break;
        }
        case mlink::NamedValueFloat::id: {
          mlink::NamedValueFloat m;
          mlink::decode(f, m);
          if (mlink::text_equals(m.name, "flags")) s.flags.push_back(m.value);
          if (mlink::text_equals(m.name, "reset")) s.reset.push_back(m.value);
          if (mlink::text_equals(m.name, "u_heave")) s.u_heave.push_back(m.value);
          break;
        }
        case mlink::Attitude::id: { mlink::Attitude m; mlink::decode(f, m); s.attitude.push_back(m); break; }
        case mlink::LocalPositionNed::id: { mlink::LocalPositionNed m; mlink::decode(f, m); s.position.push_back(m); break; }
        case mlink::ServoOutputRaw::id: { mlink::ServoOutputRaw m; mlink::decode(f, m); s.servo.push_back(m); break; }
        default: break;
      }
      EXPECT_EQ(f.sysid(), fw::vehicle_sysid);
    });
    g_tx.clear();
    return s;
  }
  uint8_t last_ack() {
    const Seen s = seen();
    return s.acks.empty() ? 255 : s.acks.back().result;
  }

  // An MS5837 reading for a depth under the default surface pressure and water density.
  static fw::ms5837::Reading reading(float depth) {
    const float counts = 10132.5f + depth * 997.0f * 9.80665f / 10.0f;
    return fw::ms5837::Reading{1500, static_cast<int32_t>(std::lround(counts))};
  }

  fw::Vehicle v;
  mlink::Sender gcs{255, 190};
  uint32_t now = 0;
  uint32_t next_hb = 0;
  float depth_m = 1.0f;
  bool depth_ok_sensor = true;
  bool gyro_ok_sensor = true;
  int16_t gyro_raw = 0;
};

bool has_text(const Seen& s, const std::string& t) {
  for (const auto& x : s.texts)
    if (x == t) return true;
  return false;
}
bool neutral(const fw::Thrust& u) { return u.vertical == 0.0f && u.left == 0.0f && u.right == 0.0f; }

// A rig brought to mode m with the link up.
void bring_up(Rig& r, Mode m) {
  r.run(200);
  r.arm(true);
  ASSERT_EQ(r.last_ack(), mlink::mav_result_accepted);
  if (m != Mode::manual) {
    r.mode(m);
    ASSERT_EQ(r.last_ack(), mlink::mav_result_accepted);
  }
  ASSERT_EQ(r.v.mode(), m);
}

}  // namespace

TEST(Vehicle, BootsDisarmedAndReportsTheResetCause) {
  Rig r(nullptr, fw::reset_watchdog);
  EXPECT_EQ(r.v.mode(), Mode::disarmed);
  r.run(1100, false);
  const Seen s = r.seen();
  ASSERT_FALSE(s.heartbeats.empty());
  Mode m;
  ASSERT_TRUE(s.heartbeats.front().mode(m));
  EXPECT_EQ(m, Mode::disarmed);
  EXPECT_FALSE(s.heartbeats.front().armed());
  EXPECT_TRUE(has_text(s, "reset: watchdog"));
  ASSERT_FALSE(s.flags.empty());
  EXPECT_TRUE(static_cast<uint32_t>(s.flags.back()) & microrov::link::flag_reset_watchdog);
  ASSERT_EQ(s.reset.size(), 1u);  // once, MCUSR's bits
  EXPECT_EQ(s.reset[0], static_cast<float>(fw::reset_watchdog));
  EXPECT_FALSE(s.u_heave.empty());
  EXPECT_FALSE(s.attitude.empty());
  EXPECT_FALSE(s.position.empty());
}

TEST(Vehicle, CorruptEepromGivesDefaultsFlagAndStatustext) {
  uint8_t img[fw::param_image_size];
  for (auto& b : img) b = 0xFF;  // erased
  Rig r(img);
  EXPECT_TRUE(r.v.params().defaulted());
  EXPECT_FLOAT_EQ(r.v.params()[fw::p_hv_kp], 400.0f);
  r.run(1100, false);
  const Seen s = r.seen();
  EXPECT_TRUE(has_text(s, "params bad: defaults"));
  ASSERT_FALSE(s.flags.empty());
  EXPECT_TRUE(static_cast<uint32_t>(s.flags.back()) & microrov::link::flag_params_defaulted);
}

TEST(Vehicle, GoodEepromIsUsedWithoutFlag) {
  fw::ParamStore p;
  p.set_defaults();
  ASSERT_EQ(p.set(fw::p_yaw_kp, 300.0f), fw::SetResult::accepted);
  uint8_t img[fw::param_image_size];
  p.image(img);
  Rig r(img);
  EXPECT_FLOAT_EQ(r.v.params()[fw::p_yaw_kp], 300.0f);
  r.run(1100, false);
  EXPECT_FALSE(static_cast<uint32_t>(r.seen().flags.back()) & microrov::link::flag_params_defaulted);
}

TEST(Vehicle, ParamSetRejectsNaNAndOutOfRangeAndRepliesWithTheValueKept) {
  Rig r;
  r.seen();
  r.param_set("HV_KP", std::numeric_limits<float>::quiet_NaN());
  Seen s = r.seen();
  ASSERT_EQ(s.params.size(), 1u);
  EXPECT_TRUE(mlink::text_equals(s.params[0].param_id, "HV_KP"));
  EXPECT_FLOAT_EQ(s.params[0].param_value, 400.0f);
  r.param_set("HV_KP", 5000.0f);
  s = r.seen();
  ASSERT_EQ(s.params.size(), 1u);
  EXPECT_FLOAT_EQ(s.params[0].param_value, 400.0f);
  r.param_set("HV_KP", 450.0f);
  s = r.seen();
  ASSERT_EQ(s.params.size(), 1u);
  EXPECT_FLOAT_EQ(s.params[0].param_value, 450.0f);
  EXPECT_EQ(s.params[0].param_index, fw::p_hv_kp);
  EXPECT_EQ(s.params[0].param_count, fw::param_count);
  EXPECT_TRUE(r.v.eeprom_dirty());  // the EEPROM writer has work
  r.param_set("NO_SUCH", 1.0f);
  EXPECT_TRUE(r.seen().params.empty());
}

TEST(Vehicle, ParamRequestListStreamsEveryParameter) {
  Rig r;
  r.send(mlink::ParamRequestList{});
  r.run(1000, false);
  const Seen s = r.seen();
  ASSERT_EQ(s.params.size(), fw::param_count);
  for (uint8_t i = 0; i < fw::param_count; ++i) EXPECT_EQ(s.params[i].param_index, i);
}

TEST(Vehicle, ArmingNeedsTheLink) {
  Rig r;
  r.arm(true);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_denied);
  EXPECT_EQ(r.v.mode(), Mode::disarmed);
  r.heartbeat();
  r.arm(true);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_accepted);
  EXPECT_EQ(r.v.mode(), Mode::manual);
}

TEST(Vehicle, SetModeNeedsArmingFirst) {
  Rig r;
  r.run(200);
  r.mode(Mode::depth_hold);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_denied);
  EXPECT_EQ(r.v.mode(), Mode::disarmed);
}

TEST(Vehicle, HeartbeatLossNeutralWithinOneSecondThenDisarmedAndRearmOnlyOnCommand) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(3.0f, 0.5f);  // far from the vehicle: the thrusters work hard
  r.run(2000);
  ASSERT_FALSE(neutral(r.tick()));
  r.seen();
  // The station goes quiet: its last heartbeat was at most 1 s ago.
  const uint32_t timeout = static_cast<uint32_t>(r.v.params()[fw::p_link_tmo_ms]);
  uint32_t last_hb = r.next_hb - 1000;
  uint32_t neutral_at = 0;
  while (r.now < last_hb + timeout + 2000) {
    const fw::Thrust u = r.tick();
    if (neutral(u) && neutral_at == 0) neutral_at = r.now;
    if (neutral_at == 0) {
      ASSERT_LT(r.now, last_hb + timeout + 1000);
    }
  }
  EXPECT_GT(neutral_at, 0u);
  EXPECT_LE(neutral_at - (last_hb + timeout), 1000u);
  EXPECT_EQ(r.v.mode(), Mode::disarmed);
  Seen s = r.seen();
  EXPECT_TRUE(has_text(s, "link lost: disarmed"));
  EXPECT_TRUE(static_cast<uint32_t>(s.flags.back()) & microrov::link::flag_link_lost);
  // Still no link: arming is refused.
  r.arm(true);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_denied);
  // The link returns: the vehicle stays disarmed until it is told to arm.
  r.next_hb = r.now;
  r.run(3000);
  EXPECT_EQ(r.v.mode(), Mode::disarmed);
  EXPECT_TRUE(neutral(r.tick()));
  r.arm(true);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_accepted);
  EXPECT_EQ(r.v.mode(), Mode::manual);
}

TEST(Vehicle, OneHertzHeartbeatsKeepTheLink) {
  Rig r;
  bring_up(r, Mode::manual);
  r.run(20000);
  EXPECT_EQ(r.v.mode(), Mode::manual);
}

TEST(Vehicle, OneLostHeartbeatKeepsTheLinkTwoDoNot) {
  // A heartbeat lost to a corrupted byte must not disarm: LINK_TMO_MS spans two 1 Hz beats.
  Rig r;
  bring_up(r, Mode::manual);
  r.run(3000);
  const uint32_t lost = r.next_hb;
  r.run(lost + 1000 - r.now, false);  // the beat due at `lost` never comes
  r.next_hb = lost + 1000;            // the next ones do
  r.run(5000);
  EXPECT_EQ(r.v.mode(), Mode::manual) << "one lost heartbeat cost the link";
  EXPECT_FALSE(has_text(r.seen(), "link lost: disarmed"));
  // The heartbeats stop: disarmed at the first tick 2.2 s after the last, 0.2 s after the second
  // that failed to come.
  const uint32_t last = r.next_hb - 1000;
  while (r.now < last + 2180) r.tick();
  EXPECT_EQ(r.v.mode(), Mode::manual);
  while (r.now < last + 2220) r.tick();
  EXPECT_EQ(r.v.mode(), Mode::disarmed);
}

TEST(Vehicle, DepthLimitAscendsWithTheOtherLoopAsBefore) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(2.0f, 0.3f);
  r.depth_m = 2.0f;
  r.run(500);
  r.seen();
  const float max_depth = r.v.params()[fw::p_depth_max_m];
  r.depth_m = max_depth + 0.2f;
  const fw::Thrust u = r.tick();
  EXPECT_FLOAT_EQ(u.vertical, -r.v.params()[fw::p_ascend_cmd]);
  EXPECT_EQ(r.v.mode(), Mode::depth_heading_hold);
  EXPECT_NE(u.left, u.right);  // the yaw loop still works on its 0.3 rad error
  EXPECT_TRUE(has_text(r.seen(), "max depth: ascending"));
  // Back above the limit less the hysteresis: depth hold resumes.
  r.depth_m = max_depth - 0.5f;
  const fw::Thrust w = r.tick();
  EXPECT_GT(w.vertical, -r.v.params()[fw::p_ascend_cmd]);
}

TEST(Vehicle, DepthSensorFaultGoesManualWithThrustersNeutral) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(3.0f, 0.0f);
  r.run(500);
  ASSERT_FALSE(neutral(r.tick()));
  r.seen();
  r.depth_ok_sensor = false;
  for (int k = 0; k < fw::SensorHealth::fault_after; ++k) r.tick();
  EXPECT_EQ(r.v.mode(), Mode::manual);
  EXPECT_TRUE(neutral(r.tick()));
  const Seen s = r.seen();
  EXPECT_TRUE(has_text(s, "depth sensor: manual"));
  // Depth modes are refused while the sensor is faulty.
  r.mode(Mode::depth_hold);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_temporarily_rejected);
}

TEST(Vehicle, ImplausibleDepthCountsAsAFault) {
  Rig r;
  bring_up(r, Mode::depth_hold);
  for (int k = 0; k < 3; ++k) {
    r.v.depth_sample(true, fw::ms5837::Reading{1500, 100}, 5000000, 6800000);
    r.v.step(r.now);
  }
  EXPECT_EQ(r.v.mode(), Mode::manual);
}

TEST(Vehicle, DeadSensorAtBootRefusesDepthModes) {
  Rig r;
  r.v.depth_sensor_dead(true);
  r.run(1100);
  const Seen s = r.seen();
  EXPECT_TRUE(has_text(s, "depth PROM CRC bad"));
  EXPECT_TRUE(static_cast<uint32_t>(s.flags.back()) & microrov::link::flag_prom_crc_bad);
  r.arm(true);
  r.seen();
  r.mode(Mode::depth_hold);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_temporarily_rejected);
  r.mode(Mode::heading_hold);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_accepted);
}

TEST(Vehicle, ControlStepEqualsMimoControllerOnTheHost) {
  Rig r;
  r.run(200);
  r.arm(true);
  const fw::Thrust first = r.tick();  // one manual tick (both loops tracking 0)
  ASSERT_TRUE(neutral(first));
  const float depth0 = r.v.depth(), psi0 = r.v.heading().heading();
  r.setpoint(2.0f, 0.4f);
  r.mode(Mode::depth_heading_hold);

  // The reference: the same configuration, the same history.
  control::MimoConfig<float> c;
  const fw::ParamStore& p = r.v.params();
  c.heave.kp = p[fw::p_hv_kp];
  c.heave.ki = p[fw::p_hv_ki];
  c.heave.ts = 20.0f * 0.001f;  // period_ms / 1000, as the firmware computes it
  c.heave.out_min = -p[fw::p_vert_max];
  c.heave.out_max = p[fw::p_vert_max];
  c.yaw.kp = p[fw::p_yaw_kp];
  c.yaw.ki = p[fw::p_yaw_ki];
  c.yaw.ts = 20.0f * 0.001f;
  c.yaw.out_min = -p[fw::p_rear_max];
  c.yaw.out_max = p[fw::p_rear_max];
  c.vertical_limit = p[fw::p_vert_max];
  c.rear_limit = p[fw::p_rear_max];
  control::MimoController<float> ref(c);
  ref.heave().set_manual(0.0f);
  ref.yaw().set_manual(0.0f);
  ref.update(0.0f, depth0, fw::wrap_pi(0.0f - psi0), 0.0f);  // the manual tick above
  ref.heave().set_automatic();
  ref.yaw().set_automatic();

  for (int k = 0; k < 500; ++k) {
    if (k % 50 == 0) r.heartbeat();
    r.depth_m = 1.0f + 0.002f * static_cast<float>(k);
    r.gyro_raw = static_cast<int16_t>(200 * std::sin(0.05 * k));
    const fw::Thrust u = r.tick();
    const float psi = r.v.heading().heading();
    const control::ThrusterCommands<float> e =
        ref.update(2.0f, r.v.depth(), fw::wrap_pi(0.4f - psi), 0.0f, 0.0f);  // the heading error wrapped
    ASSERT_EQ(u.vertical, e.vertical) << k << " uh " << r.v.controller().u_heave() << " vs "
                                      << ref.u_heave() << " depth " << r.v.depth() << " mode "
                                      << int(r.v.mode()) << " asc " << r.v.supervisor().ascending();
    ASSERT_EQ(u.left, e.left) << k;
    ASSERT_EQ(u.right, e.right) << k;
  }
}

TEST(Vehicle, HoldModesKeepASetpointSentBeforeArming) {
  Rig r;
  r.run(200);
  r.setpoint(1.5f, -0.2f);
  r.arm(true);
  r.mode(Mode::depth_heading_hold);
  EXPECT_FLOAT_EQ(r.v.depth_setpoint(), 1.5f);
  EXPECT_FLOAT_EQ(r.v.yaw_setpoint(), -0.2f);
}

TEST(Vehicle, HoldModeWithoutSetpointHoldsWhereTheVehicleIs) {
  Rig r;
  r.depth_m = 2.5f;
  bring_up(r, Mode::depth_hold);
  EXPECT_NEAR(r.v.depth_setpoint(), 2.5f, 1e-3f);
}

TEST(Vehicle, ManualSticksMapToThrusters) {
  Rig r;
  bring_up(r, Mode::manual);
  mlink::ManualControl m;
  m.x = 500;   // half forward
  m.z = 1000;  // full up (ArduSub-style, 500 neutral)
  m.r = 0;
  m.target = 1;
  r.send(m);
  const fw::Thrust u = r.tick();
  EXPECT_FLOAT_EQ(u.vertical, -500.0f);
  EXPECT_FLOAT_EQ(u.left, 150.0f);
  EXPECT_FLOAT_EQ(u.right, 150.0f);
}

// Survey legs: in depth+heading hold the stick's x is the rear pair's common mode (surge) and the
// heading loop's differential comes first when a thruster would saturate.
TEST(Vehicle, SurgeInTheHoldModesGivesWayToTheHeadingLoop) {
  auto fly = [](int16_t x) {
    Rig r;
    bring_up(r, Mode::depth_heading_hold);
    mlink::ManualControl m;
    m.x = x;
    m.z = 500;
    m.target = 1;
    r.send(m);
    r.setpoint(r.v.depth_setpoint(), r.v.yaw_setpoint() + 0.5f);  // a turn: the yaw loop asks for a differential
    return r.tick();
  };
  const fw::Thrust still = fly(0), half = fly(500), full = fly(1000);
  const float diff = (still.left - still.right) / 2.0f;
  ASSERT_GT(std::abs(diff), 20.0f);
  ASSERT_LT(std::abs(diff), 150.0f);
  // Half surge (150 units) fits beside it: the common mode is the stick's.
  EXPECT_NEAR((half.left + half.right) / 2.0f, 150.0f, 1e-3f);
  EXPECT_NEAR((half.left - half.right) / 2.0f, diff, 1e-3f);
  // Full surge (300 units) does not: the surge gives way, the differential stays whole.
  EXPECT_NEAR(std::max(std::abs(full.left), std::abs(full.right)), 300.0f, 1e-3f);
  EXPECT_NEAR((full.left - full.right) / 2.0f, diff, 1e-3f);
  EXPECT_NEAR((full.left + full.right) / 2.0f, 300.0f - std::abs(diff), 1e-3f);
  EXPECT_FLOAT_EQ(full.vertical, still.vertical);  // heave untouched
}

TEST(Vehicle, ExperimentRunsTheSeededProfileOnTheChosenAxisThenStops) {
  Rig r;
  bring_up(r, Mode::manual);
  r.param_set("EXP_PROFILE", 1.0f);
  r.param_set("EXP_DUR_S", 2.0f);
  r.param_set("EXP_STEP_S", 0.1f);
  r.param_set("EXP_SEED", 99.0f);
  r.mode(Mode::experiment);
  ASSERT_EQ(r.last_ack(), mlink::mav_result_accepted);
  fw::Experiment ref;
  ref.start(fw::Profile::prbs, 100.0f, 5, 100, 99);
  for (int k = 0; k < 100; ++k) {
    if (k % 50 == 0) r.heartbeat();  // the 2 s run outlasts LINK_TMO_MS
    const fw::Thrust u = r.tick();
    ASSERT_FLOAT_EQ(u.vertical, ref.next()) << k;
    ASSERT_EQ(u.left, 0.0f);
  }
  r.tick();
  EXPECT_EQ(r.v.mode(), Mode::manual);
  EXPECT_TRUE(has_text(r.seen(), "experiment done"));
}

TEST(Vehicle, GyroFaultLeavesHeadingModes) {
  Rig r;
  bring_up(r, Mode::heading_hold);
  r.gyro_ok_sensor = false;
  r.run(100);
  EXPECT_EQ(r.v.mode(), Mode::manual);
  EXPECT_TRUE(has_text(r.seen(), "gyro fault: manual"));
}

TEST(Vehicle, DisarmCommandStopsTheThrusters) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(3.0f, 0.0f);
  r.run(200);
  r.arm(false);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_accepted);
  EXPECT_TRUE(neutral(r.tick()));
}

namespace {

TEST(Vehicle, ParamRequestReadByIndexOrNameAndSilenceForUnknowns) {
  Rig r;
  r.run(100);
  r.seen();
  r.param_read("YAW_KI");
  Seen s = r.seen();
  ASSERT_EQ(s.params.size(), 1u);
  EXPECT_TRUE(mlink::text_equals(s.params[0].param_id, "YAW_KI"));
  EXPECT_EQ(s.params[0].param_index, fw::p_yaw_ki);
  EXPECT_EQ(s.params[0].param_value, r.v.params()[fw::p_yaw_ki]);
  EXPECT_EQ(s.params[0].param_count, fw::param_count);
  r.param_read("HV_KP", fw::p_link_tmo_ms);  // an index wins over the name
  s = r.seen();
  ASSERT_EQ(s.params.size(), 1u);
  EXPECT_TRUE(mlink::text_equals(s.params[0].param_id, "LINK_TMO_MS"));
  EXPECT_EQ(s.params[0].param_value, 2200.0f);
  r.param_read("NO_SUCH_PARAM");
  r.param_read("", fw::param_count);  // one past the last
  EXPECT_TRUE(r.seen().params.empty());
}

TEST(Vehicle, ServoOutputRawIs1500PlusTheCommands) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(1.2f, 0.3f);
  r.run(200);
  r.seen();
  // Tick by tick: a SERVO_OUTPUT_RAW carries the commands of the tick that sent it.
  int checked = 0;
  for (int k = 0; k < 20; ++k) {
    const fw::Thrust u = r.tick();
    const Seen s = r.seen();
    if (s.servo.empty()) continue;
    const mlink::ServoOutputRaw& o = s.servo.back();
    EXPECT_EQ(o.servo_raw[0], 1500 + static_cast<int>(u.vertical));
    EXPECT_EQ(o.servo_raw[1], 1500 + static_cast<int>(u.left));
    EXPECT_EQ(o.servo_raw[2], 1500 + static_cast<int>(u.right));
    EXPECT_NE(o.servo_raw[0], 1500);  // the loops are working
    EXPECT_GT(u.left, 0.0f);          // turning right to 0.3 rad
    EXPECT_EQ(o.servo_raw[3], 0);
    EXPECT_EQ(o.time_usec, (r.now - r.v.loop_period_ms()) * 1000u);
    ++checked;
  }
  EXPECT_EQ(checked, 4);  // TLM_HZ 10 of the 50 Hz ticks
}

TEST(Vehicle, RebootOnlyWhenDisarmedAndOnlyForParam1One) {
  Rig r;
  bring_up(r, Mode::manual);
  r.command(mlink::mav_cmd_preflight_reboot_shutdown, 1.0f);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_temporarily_rejected);
  EXPECT_FALSE(r.v.reboot_requested());
  r.arm(false);
  r.seen();
  r.command(mlink::mav_cmd_preflight_reboot_shutdown, 2.0f);  // shutdown: not on this vehicle
  EXPECT_EQ(r.last_ack(), mlink::mav_result_unsupported);
  EXPECT_FALSE(r.v.reboot_requested());
  r.command(mlink::mav_cmd_preflight_reboot_shutdown, 1.0f);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_accepted);
  EXPECT_TRUE(r.v.reboot_requested());
}

}  // namespace

namespace {

// A station logs a row per LOCAL_POSITION_NED: its times must keep one step, heartbeats, flags
// and the controller values notwithstanding.
TEST(Vehicle, PositionTelemetryKeepsAUniformStep) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.seen();
  r.run(10000);
  const Seen s = r.seen();
  ASSERT_GT(s.position.size(), 95u);
  for (std::size_t i = 1; i < s.position.size(); ++i) {
    ASSERT_EQ(s.position[i].time_boot_ms - s.position[i - 1].time_boot_ms, 100u) << i;
  }
  EXPECT_GE(s.heartbeats.size(), 9u);
  EXPECT_GE(s.flags.size(), 9u);
}

}  // namespace

namespace {

// The turbidity sensor: 16 ADC readings make one value, calibrated by TURB_NTU_V and TURB_OFS_V
// (EEPROM parameters); a window with a reading at a rail is flagged and sends no number.
TEST(Vehicle, TurbidityOversamplesCalibratesAndFlagsARail) {
  Rig r;
  r.run(100);
  auto feed = [&](uint16_t counts) {
    for (int k = 0; k < fw::turb_window; ++k) r.v.turbidity_sample(counts);
  };
  feed(430);  // 2.1017 V
  const float expected = (430.0f * 5.0f / 1023.0f - 0.1f) * 25.0f;
  EXPECT_NEAR(r.v.turbidity(), expected, 1e-3f);
  EXPECT_NEAR(r.v.turbidity(), 50.04f, 0.01f);
  // Oversampling: alternate 430 and 431 give the mean, half a count more.
  for (int k = 0; k < fw::turb_window; ++k) r.v.turbidity_sample(static_cast<uint16_t>(430 + (k & 1)));
  EXPECT_NEAR(r.v.turbidity(), ((430.5f * 5.0f / 1023.0f) - 0.1f) * 25.0f, 1e-3f);
  // A new calibration applies to the next window.
  r.param_set("TURB_NTU_V", 40.0f);
  feed(430);
  EXPECT_NEAR(r.v.turbidity(), (430.0f * 5.0f / 1023.0f - 0.1f) * 40.0f, 1e-3f);
  // Telemetry: "turb" goes with the controller values while valid.
  r.seen();
  for (int k = 0; k < 60; ++k) {
    r.v.turbidity_sample(430);
    r.tick();
  }
  // "turb" frames sent since g_tx was cleared.
  auto turb_frames = [] {
    std::size_t n = 0;
    mlink::Decoder d;
    d.push(g_tx.data(), g_tx.size(), [&](const mlink::Frame& f) {
      mlink::NamedValueFloat m;
      if (mlink::decode(f, m) && mlink::text_equals(m.name, "turb")) ++n;
    });
    return n;
  };
  std::size_t turb = turb_frames();
  EXPECT_GE(turb, 5u);
  // One reading at the upper rail spoils its window: flagged, and no "turb" until a clean one.
  for (int k = 0; k < 4; ++k) r.v.turbidity_sample(430);  // closes the window the 60 ticks left open
  for (int k = 0; k < fw::turb_window - 1; ++k) r.v.turbidity_sample(430);
  r.v.turbidity_sample(1023);
  EXPECT_TRUE(r.v.flags(r.now) & microrov::link::flag_turb_rail);
  g_tx.clear();
  for (int k = 0; k < 10; ++k) r.tick();
  turb = turb_frames();
  EXPECT_EQ(turb, 0u);
  feed(0);  // stuck at 0 V (a broken wire): also a rail
  EXPECT_TRUE(r.v.flags(r.now) & microrov::link::flag_turb_rail);
  feed(500);
  EXPECT_FALSE(r.v.flags(r.now) & microrov::link::flag_turb_rail);
  // Below the sensor's zero (0.1 V): 0.05 V is 10 counts, no rail, but -2 NTU (at the 40 NTU/V
  // set above) is no water.
  feed(10);
  EXPECT_FALSE(r.v.flags(r.now) & microrov::link::flag_turb_rail);
  EXPECT_TRUE(r.v.flags(r.now) & microrov::link::flag_turb_range);
  g_tx.clear();
  for (int k = 0; k < 10; ++k) r.tick();
  turb = turb_frames();
  EXPECT_EQ(turb, 0u);
  feed(19);  // 0.093 V: -0.29 NTU, within the noise of clear water: a reading
  EXPECT_FALSE(r.v.flags(r.now) & microrov::link::flag_turb_range);
  EXPECT_NEAR(r.v.turbidity(), (19 * 5.0 / 1023.0 - 0.1) * 40.0, 1e-4);
}

// ---- absurd commands are refused, not clamped or rounded ----

TEST(Vehicle, ArmWithAParam1OtherThanZeroOrOneIsDenied) {
  Rig r;
  r.run(200);
  const float inf = std::numeric_limits<float>::infinity();
  for (float p1 : {0.7f, 2.0f, -1.0f, inf, std::numeric_limits<float>::quiet_NaN(), 1e30f}) {
    r.arm(true);  // armed before each: a bad disarm must not disarm either
    ASSERT_EQ(r.last_ack(), mlink::mav_result_accepted);
    r.arm(false);
    ASSERT_EQ(r.last_ack(), mlink::mav_result_accepted);
    r.command(mlink::mav_cmd_component_arm_disarm, p1);
    EXPECT_EQ(r.last_ack(), mlink::mav_result_denied) << p1;
    EXPECT_EQ(r.v.mode(), Mode::disarmed) << p1;
    r.arm(true);
    r.command(mlink::mav_cmd_component_arm_disarm, p1 == 0.7f ? 0.3f : p1);
    EXPECT_EQ(r.last_ack(), mlink::mav_result_denied) << p1;
    EXPECT_EQ(r.v.mode(), Mode::manual) << p1;
    r.arm(false);
    r.seen();
  }
}

TEST(Vehicle, SetModeToANonIntegralOrUnknownModeIsDenied) {
  Rig r;
  bring_up(r, Mode::manual);
  const float inf = std::numeric_limits<float>::infinity();
  for (float m : {5.5f, 3.999f, 0.5f, -1.0f, 6.0f, 255.0f, inf, -inf, std::numeric_limits<float>::quiet_NaN(), 1e30f}) {
    r.command(mlink::mav_cmd_do_set_mode, 1.0f, m);
    EXPECT_EQ(r.last_ack(), mlink::mav_result_denied) << m;
    EXPECT_EQ(r.v.mode(), Mode::manual) << m;
  }
  r.mode(Mode::depth_heading_hold);
  EXPECT_EQ(r.last_ack(), mlink::mav_result_accepted);
  EXPECT_EQ(r.v.mode(), Mode::depth_heading_hold);
}

TEST(Vehicle, DepthSetpointOutOfRangeIsRefusedAndSaid) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(1.5f, 0.2f);
  r.run(200);
  r.seen();
  const float inf = std::numeric_limits<float>::infinity();
  const float max = r.v.params()[fw::p_depth_max_m];
  for (float z : {inf, -inf, 1e30f, -1e30f, -0.01f, max + 0.01f}) {
    r.setpoint(z, 0.4f);
    r.run(100);
    EXPECT_FLOAT_EQ(r.v.depth_setpoint(), 1.5f) << z;
    EXPECT_FLOAT_EQ(r.v.yaw_setpoint(), 0.2f) << z << ": a refused message changes nothing";
    EXPECT_TRUE(has_text(r.seen(), "depth setpoint refused: range")) << z;
  }
  // The thrusters never went to their limit for it.
  EXPECT_LT(std::fabs(r.tick().vertical), r.v.params()[fw::p_vert_max]);
  for (float z : {0.0f, max}) {
    r.setpoint(z, 0.2f);
    EXPECT_FLOAT_EQ(r.v.depth_setpoint(), z);
  }
  EXPECT_FALSE(has_text(r.seen(), "depth setpoint refused: range"));
  // NaN is a depth not given (the station's "leave it"): the yaw applies, the depth stays.
  r.setpoint(std::numeric_limits<float>::quiet_NaN(), 0.6f);
  EXPECT_FLOAT_EQ(r.v.depth_setpoint(), max);
  EXPECT_FLOAT_EQ(r.v.yaw_setpoint(), 0.6f);
  EXPECT_FALSE(has_text(r.seen(), "depth setpoint refused: range"));
}

TEST(Vehicle, YawSetpointOutOfRangeIsRefusedAndSaid) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(1.0f, 0.2f);
  r.seen();
  const float inf = std::numeric_limits<float>::infinity();
  const float pi = 3.14159265f;
  for (float yaw : {90.0f, -10.0f, 3.01f * pi, -3.01f * pi, inf, -inf}) {
    r.setpoint(2.0f, yaw);
    r.run(100);
    EXPECT_FLOAT_EQ(r.v.yaw_setpoint(), 0.2f) << yaw;
    EXPECT_FLOAT_EQ(r.v.depth_setpoint(), 1.0f) << yaw;
    EXPECT_TRUE(has_text(r.seen(), "yaw setpoint refused: range")) << yaw;
  }
  r.setpoint(1.0f, 2.5f * pi);  // within +-3 pi: wrapped
  EXPECT_NEAR(r.v.yaw_setpoint(), 0.5f * pi, 1e-5f);
  EXPECT_FALSE(has_text(r.seen(), "yaw setpoint refused: range"));
  r.setpoint(1.7f, std::numeric_limits<float>::quiet_NaN());  // a yaw not given
  EXPECT_FLOAT_EQ(r.v.depth_setpoint(), 1.7f);
  EXPECT_NEAR(r.v.yaw_setpoint(), 0.5f * pi, 1e-5f);
  EXPECT_FALSE(has_text(r.seen(), "yaw setpoint refused: range"));
}

TEST(Vehicle, SetpointInAnotherFrameIsRefused) {
  Rig r;
  bring_up(r, Mode::depth_heading_hold);
  r.setpoint(1.0f, 0.2f);
  r.seen();
  mlink::SetPositionTargetLocalNed t = mlink::depth_yaw_target(2.0f, 0.5f, 1, 1, r.now);
  t.coordinate_frame = 0;  // MAV_FRAME_GLOBAL: z would be an altitude
  r.send(t);
  r.run(100);
  EXPECT_FLOAT_EQ(r.v.depth_setpoint(), 1.0f);
  EXPECT_FLOAT_EQ(r.v.yaw_setpoint(), 0.2f);
  EXPECT_TRUE(has_text(r.seen(), "setpoint refused: frame"));
}

TEST(Vehicle, SticksOutOfRangeAreRefusedAndSaid) {
  Rig r;
  bring_up(r, Mode::manual);
  auto sticks = [&](int16_t x, int16_t z, int16_t rr) {
    mlink::ManualControl m;
    m.x = x;
    m.z = z;
    m.r = rr;
    m.target = 1;
    r.send(m);
    return r.tick();
  };
  const fw::Thrust held = sticks(200, 400, 100);
  r.seen();
  struct Axes {
    int16_t x, z, r;
  };
  for (const Axes a : {Axes{1001, 500, 0}, Axes{-1001, 500, 0}, Axes{0, -1, 0}, Axes{0, 1001, 0}, Axes{0, 500, 32000},
                       Axes{-32768, 500, 0}, Axes{0, -1000, 0}}) {
    const fw::Thrust u = sticks(a.x, a.z, a.r);
    EXPECT_EQ(u.vertical, held.vertical) << a.x << " " << a.z << " " << a.r;
    EXPECT_EQ(u.left, held.left) << a.x << " " << a.z << " " << a.r;
    EXPECT_EQ(u.right, held.right) << a.x << " " << a.z << " " << a.r;
    r.run(100);
    EXPECT_TRUE(has_text(r.seen(), "sticks refused: range")) << a.x << " " << a.z << " " << a.r;
  }
  // INT16_MAX is an axis not used: neutral, the others applied.
  const fw::Thrust u = sticks(32767, 1000, 32767);
  EXPECT_FLOAT_EQ(u.vertical, -500.0f);
  EXPECT_FLOAT_EQ(u.left, 0.0f);
  EXPECT_FLOAT_EQ(u.right, 0.0f);
  const fw::Thrust edge = sticks(1000, 0, -1000);
  EXPECT_FLOAT_EQ(edge.vertical, 500.0f);
  r.run(100);
  EXPECT_FALSE(has_text(r.seen(), "sticks refused: range"));
}

TEST(Vehicle, ParamSetOfEveryParameterRefusesNonFiniteAndOutOfRangeAndAnswersTheValueKept) {
  Rig r;
  r.seen();
  const float inf = std::numeric_limits<float>::infinity();
  for (uint8_t i = 0; i < fw::param_count; ++i) {
    const fw::ParamInfo p = fw::param_info(i);
    char name[17] = {};
    char id[16];
    fw::param_name(i, id);
    for (int k = 0; k < 16; ++k) name[k] = id[k];
    const float kept = r.v.params()[i];
    const float below = p.min - (std::fabs(p.min) * 1e-3f + 1e-3f), above = p.max + (std::fabs(p.max) * 1e-3f + 1e-3f);
    for (float v : {std::numeric_limits<float>::quiet_NaN(), inf, -inf, below, above, 1e30f, -1e30f}) {
      r.param_set(name, v);
      const Seen s = r.seen();
      ASSERT_EQ(s.params.size(), 1u) << name << " " << v;
      EXPECT_EQ(s.params[0].param_index, i) << name;
      EXPECT_EQ(s.params[0].param_value, kept) << name << " " << v;
      EXPECT_EQ(r.v.params()[i], kept) << name << " " << v;
    }
    if (p.integer) {
      r.param_set(name, p.min + 0.5f);
      EXPECT_EQ(r.seen().params.at(0).param_value, kept) << name << ": not whole";
    }
  }
}

}  // namespace
