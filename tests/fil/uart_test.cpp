// The UART bridge: MAVLink frames round trip through the echo probe, bursts longer than the
// emulated UART's FIFO survive (XON/XOFF), and bytes are paced at the firmware's baud rate.
#include <gtest/gtest.h>

#include <vector>

#include "fil_test_support.hpp"
#include "microrov/fil/uart_bridge.hpp"
#include "microrov/link/link.hpp"

namespace microrov::fil {
namespace {

using test::append;
using test::probe;

TEST(UartBridge, MavlinkFramesRoundTripThroughTheFirmware) {
  Emulator emu(probe("echo"));
  UartBridge uart(emu);
  emu.run_for(cycles_per_ms);  // the probe enables its UART
  link::Sender station(255, 190);
  std::vector<std::uint8_t> tx;
  for (int i = 0; i < 40; ++i) {  // ~4 kB: many times the UART's receive FIFO
    link::ParamSet p;
    p.param_value = static_cast<float>(i) * 0.5f;
    p.target_system = 1;
    link::set_text(p.param_id, "HV_KP");
    append(tx, station, p);
    append(tx, station, link::depth_yaw_target(1.0f + static_cast<float>(i), 0.25f, 1, 1, static_cast<std::uint32_t>(i)));
  }
  uart.send(tx);
  std::vector<std::uint8_t> rx;
  ASSERT_TRUE(test::run_until(emu, 1.0, [&] {
    const std::vector<std::uint8_t> b = uart.receive();
    rx.insert(rx.end(), b.begin(), b.end());
    return rx.size() >= tx.size();
  }));
  EXPECT_EQ(rx, tx);
  EXPECT_EQ(uart.bytes_to_vehicle(), tx.size());
  EXPECT_EQ(uart.pending(), 0u);

  link::Decoder dec;
  int params = 0, targets = 0;
  dec.push(rx.data(), rx.size(), [&](const link::Frame& f) {
    link::ParamSet p;
    link::SetPositionTargetLocalNed t;
    if (link::decode(f, p)) {
      EXPECT_FLOAT_EQ(p.param_value, static_cast<float>(params) * 0.5f);
      ++params;
    } else if (link::decode(f, t)) {
      EXPECT_FLOAT_EQ(t.z, 1.0f + static_cast<float>(targets));
      ++targets;
    }
  });
  EXPECT_EQ(params, 40);
  EXPECT_EQ(targets, 40);
  EXPECT_EQ(dec.stats().crc_errors, 0u);
}

TEST(UartBridge, PacesBytesAtTheFirmwaresBaudRate) {
  Emulator emu(probe("echo"));
  UartBridge uart(emu);
  emu.run_for(cycles_per_ms);
  EXPECT_EQ(uart.cycles_per_byte(), 1360u);  // UBRR 16, U2X: 117.6 kbaud, 10 bits a byte
  uart.send(std::vector<std::uint8_t>(100, 0x42));
  emu.run_for(cycles_per_ms * 5);
  // 5 ms at 11.76 kbyte/s: about 58 bytes through, not all 100.
  EXPECT_NEAR(static_cast<double>(uart.bytes_to_vehicle()), 5e-3 * 16e6 / 1360.0, 2.0);
}

}  // namespace
}  // namespace microrov::fil
