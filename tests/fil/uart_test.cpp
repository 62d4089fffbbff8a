// The UART bridge: MAVLink frames round trip through the echo probe, bursts longer than the
// emulated UART's FIFO survive (XON/XOFF), and the station decodes the vehicle's frames.
#include <gtest/gtest.h>

#include <vector>

#include "fil_test_support.hpp"
#include "microrov/fil/ground_station.hpp"
#include "microrov/fil/uart_bridge.hpp"
#include "microrov/link/link.hpp"

namespace microrov::fil {
namespace {

using test::probe;

template <typename Msg>
void append(std::vector<std::uint8_t>& out, link::Sender& s, const Msg& m) {
  std::uint8_t buf[link::frame_capacity<Msg>()];
  const std::uint16_t n = s.encode(buf, m);
  for (std::size_t i = 0; i < n && i < sizeof buf; ++i) out.push_back(buf[i]);
}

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

TEST(GroundStation, DecodesWhatTheVehicleSends) {
  Emulator emu(probe("echo"));
  UartBridge uart(emu);
  GroundStation gs(uart);
  emu.run_for(cycles_per_ms);
  // Frames as the vehicle would send them, echoed back by the probe.
  link::Sender vehicle(1, 1);
  std::vector<std::uint8_t> tx;
  append(tx, vehicle, link::vehicle_heartbeat(link::Mode::depth_heading_hold));
  link::ParamValue pv;
  pv.param_value = 400.0f;
  link::set_text(pv.param_id, "HV_KP");
  append(tx, vehicle, pv);
  link::NamedValueFloat nv;
  nv.value = 12.5f;
  link::set_text(nv.name, "u_heave");
  append(tx, vehicle, nv);
  link::Attitude att;
  att.yaw = 0.5f;
  append(tx, vehicle, att);
  tx.push_back(0x00);  // noise between frames
  link::Statustext st;
  link::set_text(st.text, "boot");
  append(tx, vehicle, st);
  gs.raw(tx);
  ASSERT_TRUE(test::run_until(emu, 0.1, [&] {
    gs.poll();
    return gs.view().statustext.size() == 1;
  }));
  const VehicleView& v = gs.view();
  ASSERT_TRUE(v.heartbeat.has_value());
  EXPECT_TRUE(v.heartbeat->armed());
  EXPECT_FLOAT_EQ(v.params.at("HV_KP"), 400.0f);
  EXPECT_FLOAT_EQ(v.named.at("u_heave"), 12.5f);
  EXPECT_FLOAT_EQ(v.attitude->yaw, 0.5f);
  EXPECT_EQ(v.statustext.front(), "boot");
}

}  // namespace
}  // namespace microrov::fil
