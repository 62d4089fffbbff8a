// The vehicle's firmware on the rig with its I2C bus broken under it: the depth sensor stops
// answering (NACK) or a chip holds SDA low (a stuck bus). The failsafe must act on the firmware
// image as the host tests say it does: manual mode, sticks neutral, a STATUSTEXT and the fault
// bit, no watchdog reset, and recovery once the bus is back. A minimal ground station (1 Hz
// heartbeats, frames decoded) talks to the emulated UART directly.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "microrov/fil/rig.hpp"
#include "microrov/fil/twi_bus.hpp"
#include "microrov/link/link.hpp"
#include "microrov/link/vehicle_flags.hpp"

namespace microrov::fil {
namespace {

struct Bench {
  Bench() : rig(options()) {
    rig.settle(1.0, 0.0);
    run(1.0);
  }
  static RigOptions options() {
    RigOptions o;
    o.elf = MICROROV_FIL_FIRMWARE_ELF;
    return o;
  }

  template <typename Msg>
  void send(const Msg& m) {
    std::uint8_t buf[link::frame_capacity<Msg>()];
    rig.uart().send(buf, gcs.encode(buf, m));
  }
  void command(std::uint16_t cmd, float p1, float p2 = 0.0f) {
    link::CommandLong c;
    c.command = cmd;
    c.param[0] = p1;
    c.param[1] = p2;
    c.target_system = 1;
    send(c);
  }
  // Emulated seconds with the vehicle held still at 1 m, heartbeats at 1 Hz.
  void run(double s) {
    const double end = t + s;
    while (t < end) {
      if (t >= next_hb) {
        link::Heartbeat h;
        h.type = 6;  // MAV_TYPE_GCS
        send(h);
        next_hb += 1.0;
      }
      rig.hold();
      t += rig.physics_step_s();
      const std::vector<std::uint8_t> b = rig.uart().receive();
      rx.push(b.data(), b.size(), [&](const link::Frame& f) { on_frame(f); });
    }
  }
  void on_frame(const link::Frame& f) {
    link::Heartbeat h;
    link::CommandAck a;
    link::Statustext st;
    link::NamedValueFloat nv;
    if (link::decode(f, h)) heartbeat = h;
    if (link::decode(f, a)) ack = a.result;
    if (link::decode(f, st)) {
      char text[51];
      link::copy_text(text, sizeof text, st.text);
      texts.emplace_back(text);
    }
    if (link::decode(f, nv) && link::text_equals(nv.name, "flags")) flags = static_cast<unsigned>(nv.value);
  }
  bool said(const std::string& what) const {
    for (const std::string& x : texts)
      if (x.find(what) != std::string::npos) return true;
    return false;
  }
  link::Mode mode() const {
    link::Mode m = link::Mode::disarmed;
    if (heartbeat) heartbeat->mode(m);
    return m;
  }
  bool neutral() const {
    const vehicle::Commands c = rig.outputs().commands();
    return c.vertical == 0.0 && c.left == 0.0 && c.right == 0.0;
  }
  // Armed, in depth + heading hold at 1.5 m: the vertical thruster works.
  void dive() {
    command(link::mav_cmd_component_arm_disarm, 1.0f);
    run(0.3);
    ASSERT_EQ(ack, link::mav_result_accepted);
    send(link::depth_yaw_target(1.5f, 0.0f, 1, 1, 0));
    command(link::mav_cmd_do_set_mode, 1.0f, static_cast<float>(link::Mode::depth_heading_hold));
    run(1.0);
    ASSERT_EQ(ack, link::mav_result_accepted);
    ASSERT_EQ(mode(), link::Mode::depth_heading_hold);
    ASSERT_FALSE(neutral());
    ASSERT_FALSE(flags & link::flag_depth_fault);
  }

  Rig rig;
  link::Sender gcs{255, 190};
  link::Decoder rx;
  double t = 0.0, next_hb = 0.0;
  std::optional<link::Heartbeat> heartbeat;
  std::optional<std::uint8_t> ack;
  std::vector<std::string> texts;
  unsigned flags = 0;
};

// The depth fault on the image: manual mode with the sticks neutral (no depth to hold), the
// text and the flag; depth modes refused while it lasts; a run of good samples clears it.
void expect_depth_failsafe(Bench& b, const char* fault) {
  b.run(1.2);  // a vehicle heartbeat (1 Hz) since the fault
  EXPECT_EQ(b.mode(), link::Mode::manual) << fault;
  EXPECT_TRUE(b.heartbeat && b.heartbeat->armed()) << fault;
  EXPECT_TRUE(b.neutral()) << fault << ": the thrusters should be neutral in manual with the sticks neutral";
  EXPECT_TRUE(b.said("depth sensor: manual")) << fault;
  EXPECT_TRUE(b.flags & link::flag_depth_fault) << fault;
  b.command(link::mav_cmd_do_set_mode, 1.0f, static_cast<float>(link::Mode::depth_hold));
  b.run(0.3);
  EXPECT_EQ(b.ack, link::mav_result_temporarily_rejected) << fault;
  EXPECT_EQ(b.rig.emulator().resets(), 0) << fault;
}

void expect_recovery(Bench& b, const char* fault) {
  b.run(2.2);  // 50 good samples at 50 Hz, less every 16th (a temperature), then a "flags"
  EXPECT_FALSE(b.flags & link::flag_depth_fault) << fault;
  b.command(link::mav_cmd_do_set_mode, 1.0f, static_cast<float>(link::Mode::depth_hold));
  b.run(0.3);
  EXPECT_EQ(b.ack, link::mav_result_accepted) << fault;
  EXPECT_EQ(b.rig.emulator().resets(), 0) << fault;
}

TEST(FirmwareI2cFaults, DepthSensorThatStopsAnsweringTripsTheFailsafe) {
  Bench b;
  b.dive();
  b.rig.depth_sensor().set_responding(false);
  expect_depth_failsafe(b, "NACK");
  EXPECT_GT(b.rig.emulator().twi().nacks(), 10u);
  b.rig.depth_sensor().set_responding(true);
  expect_recovery(b, "NACK");
}

TEST(FirmwareI2cFaults, StuckBusTripsTheFailsafeWithoutStallingTheLoop) {
  Bench b;
  b.dive();
  b.rig.emulator().twi().set_sda_stuck_low(true);
  expect_depth_failsafe(b, "SDA held low");
  EXPECT_TRUE(b.said("gyro fault: manual")) << "the gyro shares the bus";
  EXPECT_TRUE(b.flags & link::flag_gyro_fault);
  // The loop goes on: heartbeats and the link watchdog still run (each transfer times out in
  // about 1 ms), and the vehicle is still armed.
  const std::size_t texts = b.texts.size();
  b.run(3.0);
  EXPECT_TRUE(b.heartbeat && b.heartbeat->armed());
  EXPECT_EQ(b.texts.size(), texts) << "no watchdog reset, no new fault";
  b.rig.emulator().twi().set_sda_stuck_low(false);
  expect_recovery(b, "SDA held low");
  EXPECT_FALSE(b.flags & link::flag_gyro_fault);
}

}  // namespace
}  // namespace microrov::fil
