// The emulated chips and the thruster decoding, against the probe firmwares.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "fil_test_support.hpp"
#include "microrov/fil/cycle_probe.hpp"
#include "microrov/fil/mpu6050.hpp"
#include "microrov/fil/ms5837.hpp"
#include "microrov/fil/rig.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/fil/thruster_outputs.hpp"
#include "microrov/fil/twi_bus.hpp"
#include "microrov/fil/uart_bridge.hpp"

namespace microrov::fil {
namespace {

using test::probe;

std::uint32_t be24(const std::uint8_t* p) { return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2]; }

TEST(Ms5837Model, DefaultPromCarriesItsCrc) {
  const Ms5837Prom p = ms5837_default_prom();
  EXPECT_EQ(p[0] >> 12, ms5837_crc4(p));
  Ms5837Prom bad = p;
  bad[3] ^= 0x0100;
  EXPECT_NE(bad[0] >> 12, ms5837_crc4(bad));
}

TEST(Ms5837Model, CompensatesTheDatasheetExample) {
  // Datasheet example D1 4958179, D2 6815414: dT -5962, 3999.8 mbar; TEMP 19.82 degC with
  // integer division truncating toward zero, and the second order leaves both unchanged here.
  const Ms5837Reading r = ms5837_compensate(ms5837_default_prom(), 4958179, 6815414);
  EXPECT_EQ(r.temperature_centideg, 1982);
  EXPECT_EQ(r.pressure_decimbar, 39998);
}

TEST(Ms5837Model, CodesCompensateBackWithinQuantisation) {
  const Ms5837Prom prom = ms5837_default_prom();
  for (double t : {-20.0, 2.0, 15.0, 19.99, 20.0, 35.0})
    for (double p : {1013.25, 1013.25 + 0.05, 1100.0, 1500.123, 4000.0}) {
      const Ms5837Codes c = ms5837_codes(prom, p, t);
      const Ms5837Reading r = ms5837_compensate(prom, c.d1, c.d2);
      EXPECT_NEAR(r.pressure_decimbar / 10.0, p, 0.05 + 1e-9) << p << " mbar at " << t << " degC";
      EXPECT_NEAR(r.temperature_centideg / 100.0, t, 0.005 + 1e-9) << t << " degC";
    }
}

// The TWI probe's report: PROM, ADC read too early, D1, D1 read again, D2, WHO_AM_I, GYRO_ZOUT,
// and whether a chip answered at an empty address.
struct TwiReport {
  std::vector<std::uint16_t> prom;
  std::uint32_t early = 0, d1 = 0, again = 0, d2 = 0;
  std::uint8_t who_am_i = 0;
  std::int16_t gyro_z = 0;
  std::uint8_t empty_address_acked = 0;
};

bool parse_report(const std::vector<std::uint8_t>& bytes, TwiReport& out) {
  for (std::size_t i = 0; i + 34 <= bytes.size(); ++i) {
    if (bytes[i] != 0xA5 || bytes[i + 1] != 0x5A || bytes[i + 33] != 0x0D) continue;
    const std::uint8_t* r = bytes.data() + i;
    out.prom.clear();
    for (int k = 0; k < 7; ++k) out.prom.push_back(static_cast<std::uint16_t>((r[2 + 2 * k] << 8) | r[3 + 2 * k]));
    out.early = be24(r + 16);
    out.d1 = be24(r + 19);
    out.again = be24(r + 22);
    out.d2 = be24(r + 25);
    out.who_am_i = r[28];
    out.gyro_z = static_cast<std::int16_t>((r[29] << 8) | r[30]);
    out.empty_address_acked = r[31];
    return true;
  }
  return false;
}

TEST(I2cDevices, ProbeReadsPromConversionsAndGyro) {
  Emulator emu(probe("twi"));
  Ms5837 ms(emu);
  Mpu6050 mpu(emu);
  UartBridge uart(emu);
  const double pressure = 1013.25 + 997.0 * 9.80665 * 1.234 / 100.0;
  ms.set_conditions(pressure, 15.0);
  mpu.set_yaw_rate(0.3);
  std::vector<std::uint8_t> rx;
  TwiReport r;
  ASSERT_TRUE(test::run_until(emu, 0.2, [&] {
    const std::vector<std::uint8_t> b = uart.receive();
    rx.insert(rx.end(), b.begin(), b.end());
    return parse_report(rx, r);
  }));
  ASSERT_EQ(r.prom.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(r.prom[i], ms.prom()[i]) << "PROM word " << i;
  Ms5837Prom read_back{};
  std::copy(r.prom.begin(), r.prom.end(), read_back.begin());
  EXPECT_EQ(read_back[0] >> 12, ms5837_crc4(read_back));
  EXPECT_EQ(r.early, 0u) << "ADC read before the conversion completed";
  EXPECT_EQ(r.again, 0u) << "ADC read twice";
  const Ms5837Reading c = ms5837_compensate(read_back, r.d1, r.d2);
  EXPECT_NEAR(c.pressure_decimbar / 10.0, pressure, 0.05 + 1e-9);
  EXPECT_NEAR(c.temperature_centideg / 100.0, 15.0, 0.005 + 1e-9);
  EXPECT_EQ(r.who_am_i, 0x68);
  EXPECT_EQ(r.gyro_z, static_cast<std::int16_t>(std::lround(0.3 * 180.0 / std::numbers::pi * 131.0)));
  EXPECT_EQ(r.empty_address_acked, 0);
  EXPECT_GE(ms.conversions(), 2u);
}

TEST(I2cDevices, GyroFollowsTheRateAndSaturates) {
  Emulator emu(probe("twi"));
  Ms5837 ms(emu);
  Mpu6050 mpu(emu);
  UartBridge uart(emu);
  for (double rate : {-0.5, 0.0, 1.0, -10.0}) {
    mpu.set_yaw_rate(rate);
    emu.run_for(cycles_per_ms * 15);  // a full report after the change
    uart.receive();
    std::vector<std::uint8_t> rx;
    TwiReport r;
    ASSERT_TRUE(test::run_until(emu, 0.1, [&] {
      const std::vector<std::uint8_t> b = uart.receive();
      rx.insert(rx.end(), b.begin(), b.end());
      return parse_report(rx, r);
    }));
    EXPECT_EQ(r.gyro_z, mpu.gyro_z_counts(rate)) << rate << " rad/s";
  }
  EXPECT_EQ(mpu.gyro_z_counts(-10.0), -32768);
  EXPECT_EQ(mpu.gyro_z_counts(1.0), 7506);
}

// The faults the firmware's tests inject: a chip that stops answering NACKs its address (the
// probe then reads the bus's idle 0xFF), and SDA held low lets no START through until released.
TEST(I2cDevices, AChipThatStopsAnsweringIsNackedAndAStuckBusHoldsTheStart) {
  Emulator emu(probe("twi"));
  Ms5837 ms(emu);
  Mpu6050 mpu(emu);
  UartBridge uart(emu);
  std::vector<std::uint8_t> rx;
  TwiReport r;
  auto next_report = [&](double timeout_s) {
    rx.clear();
    uart.receive();
    return test::run_until(emu, timeout_s, [&] {
      const std::vector<std::uint8_t> b = uart.receive();
      rx.insert(rx.end(), b.begin(), b.end());
      return parse_report(rx, r);
    });
  };
  ASSERT_TRUE(next_report(0.2));
  EXPECT_EQ(r.prom[1], ms.prom()[1]);
  ms.set_responding(false);
  const std::uint64_t nacks = emu.twi().nacks();
  ASSERT_TRUE(next_report(0.2));
  ASSERT_TRUE(next_report(0.2));  // a whole report with the chip silent
  for (std::uint16_t w : r.prom) EXPECT_EQ(w, 0xFFFF);
  EXPECT_EQ(r.who_am_i, 0x68) << "the other chip on the bus still answers";
  EXPECT_GT(emu.twi().nacks(), nacks + 7);
  ms.set_responding(true);
  ASSERT_TRUE(next_report(0.2));
  ASSERT_TRUE(next_report(0.2));
  EXPECT_EQ(r.prom[1], ms.prom()[1]);

  emu.twi().set_sda_stuck_low(true);
  EXPECT_TRUE(emu.twi().sda_stuck_low());
  next_report(0.05);  // a report under way may still finish
  EXPECT_FALSE(next_report(0.1)) << "a report with SDA held low";
  emu.twi().set_sda_stuck_low(false);
  ASSERT_TRUE(next_report(0.2));
  ASSERT_TRUE(next_report(0.2));
  EXPECT_EQ(r.prom[1], ms.prom()[1]);
  EXPECT_EQ(r.who_am_i, 0x68);
}

// Sends one probe_pwm packet and waits for its answer.
void set_channel(Emulator& emu, UartBridge& uart, std::uint8_t ch, std::uint8_t duty, bool forward) {
  uart.send({0x55, ch, duty, static_cast<std::uint8_t>(forward ? 1 : 0)});
  std::vector<std::uint8_t> rx;
  ASSERT_TRUE(test::run_until(emu, 0.05, [&] {
    const std::vector<std::uint8_t> b = uart.receive();
    rx.insert(rx.end(), b.begin(), b.end());
    return rx.size() >= 2;
  }));
  EXPECT_EQ(rx[0], 0xAA);
  EXPECT_EQ(rx[1], ch);
}

TEST(ThrusterOutputs, DutyAndDirectionGiveTheCommands) {
  Emulator emu(probe("pwm"));
  ThrusterOutputs out(emu, 500.0, 300.0);
  UartBridge uart(emu);
  emu.run_for(cycles_per_ms);
  vehicle::Commands c = out.commands();
  EXPECT_EQ(c.vertical, 0.0);
  EXPECT_EQ(c.left, 0.0);
  EXPECT_EQ(c.right, 0.0);

  // The contract's mapping: duty = round(255 |u| / max), direction HIGH for u >= 0.
  auto duty_of = [](double u, double max) { return static_cast<std::uint8_t>(std::lround(255.0 * std::abs(u) / max)); };
  set_channel(emu, uart, 0, duty_of(250.0, 500.0), true);
  set_channel(emu, uart, 1, duty_of(-300.0, 300.0), false);
  set_channel(emu, uart, 2, duty_of(60.0, 300.0), true);
  c = out.commands();
  EXPECT_NEAR(c.vertical, 250.0, 500.0 / 510.0);
  EXPECT_DOUBLE_EQ(c.left, -300.0);
  EXPECT_NEAR(c.right, 60.0, 300.0 / 510.0);
  const OutputState s = out.state();
  EXPECT_TRUE(s.vertical.forward);
  EXPECT_FALSE(s.left.forward);
  EXPECT_TRUE(s.right.pwm_ok);

  set_channel(emu, uart, 0, duty_of(-100.0, 500.0), false);
  set_channel(emu, uart, 2, 0, true);
  c = out.commands();
  EXPECT_NEAR(c.vertical, -100.0, 500.0 / 510.0);
  EXPECT_EQ(c.right, 0.0);
}

TEST(CycleProbe, CountsTheStepBetweenGpior0Writes) {
  Emulator emu(probe("cycles"));
  CycleProbe probe_(emu);
  emu.run_for(cycles_per_ms * 205);
  const CycleStats s = probe_.stats();
  EXPECT_GE(s.steps, 9u);
  EXPECT_LE(s.steps, 11u);
  // 3000 cycles of delay plus the OUT that ends the step.
  EXPECT_GE(s.max, 3000u);
  EXPECT_LE(s.max, 3004u);
  EXPECT_NEAR(s.mean, static_cast<double>(s.max), 1.0);
}

TEST(Rig, LockStepAppliesTheDecodedCommandsToTheVehicle) {
  RigOptions o;
  o.elf = probe("pwm");
  Rig rig(o);
  rig.settle(1.0, 0.0);
  rig.run_for(0.01);
  EXPECT_EQ(rig.commands().vertical, 0.0);
  rig.uart().send({0x55, 0, 255, 1});  // full down thrust
  rig.run_for(0.5);
  EXPECT_DOUBLE_EQ(rig.commands().vertical, 500.0);
  EXPECT_GT(rig.simulator().truth().thrust_vertical_n, 0.0);
  EXPECT_NEAR(rig.simulator().time(), 0.51, 1e-9);
  EXPECT_NEAR(rig.emulator().seconds(), 0.51, 1e-6);
  EXPECT_NEAR(rig.pressure_mbar(1.0), 1013.25 + 97.77, 0.01);
}

TEST(Rig, RefusesAPhysicsStepTooCoarseForTheLockStep) {
  RigOptions o;
  o.elf = probe("pwm");
  vehicle::VehicleParams p = vehicle::default_params();
  p.internal_step_s = 0.02;  // an ensemble sample's fast step
  o.params = p;
  try {
    Rig rig(o);
    ADD_FAILURE() << "a 20 ms lock-step was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.internal_step_s is 0.02"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace microrov::fil
