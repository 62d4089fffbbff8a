// The ground station (station::Station) over the emulated UART (station::FilTransport): it
// decodes what the vehicle sends, here frames echoed back by a probe firmware.
#include <gtest/gtest.h>

#include <vector>

#include "fil_test_support.hpp"
#include "microrov/link/link.hpp"
#include "microrov/station/fil_transport.hpp"
#include "microrov/station/station.hpp"

namespace microrov::fil {
namespace {

using test::append;
using test::probe;

TEST(GroundStation, DecodesWhatTheVehicleSends) {
  station::FilTransportOptions o;
  o.elf = probe("echo");
  station::FilTransport fil(o);
  station::StationOptions so;
  so.step_s = 1e-3;  // the rig's physics step
  station::Station gs(fil, so);
  gs.step();  // the probe enables its UART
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
  gs.send_raw(tx.data(), tx.size());
  ASSERT_TRUE(gs.run_until([&] { return gs.vehicle().statustext.size() == 1; }, 0.1));
  const station::VehicleState& v = gs.vehicle();
  ASSERT_TRUE(v.heartbeat.has_value());
  EXPECT_TRUE(v.heartbeat->armed());
  EXPECT_FLOAT_EQ(v.params.at("HV_KP"), 400.0f);
  EXPECT_FLOAT_EQ(v.named.at("u_heave"), 12.5f);
  EXPECT_FLOAT_EQ(v.attitude->yaw, 0.5f);
  EXPECT_EQ(v.statustext.front(), "boot");
}

}  // namespace
}  // namespace microrov::fil
