// Frames encoded by node-mavlink (an independent MAVLink implementation, tests/station/interop)
// are accepted by our decoder and decode to the values that were sent; the vehicle's logic acts
// on them. The other direction (node-mavlink decoding our traffic) is tests/station/interop/run.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "microrov/link/link.hpp"
#include "microrov/station/sim_transport.hpp"
#include "microrov/station/station.hpp"

namespace microrov::station {
namespace {

TEST(MavlinkInterop, FramesFromNodeMavlinkDecodeToWhatWasSent) {
  const std::string dir = MICROROV_INTEROP_DIR;
  const std::string bin = dir + "/node_frames.bin";
  ASSERT_EQ(std::system(("cd '" + dir + "' && node encode_frames.mjs '" + bin + "'").c_str()), 0);
  std::ifstream in(bin, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  const nlohmann::json sent = nlohmann::json::parse(std::ifstream(bin + ".json"));
  ASSERT_EQ(sent.size(), 8u);
  link::Decoder d;
  // A Frame views the decoder's buffer: keep a copy of each frame's bytes.
  std::vector<std::vector<std::uint8_t>> copies;
  d.push(bytes.data(), bytes.size(), [&](const link::Frame& f) { copies.emplace_back(f.data, f.data + f.size); });
  std::vector<link::Frame> frames;
  for (const auto& c : copies) frames.push_back(link::Frame{c.data(), static_cast<std::uint16_t>(c.size())});
  EXPECT_EQ(d.stats().crc_errors, 0u);
  EXPECT_EQ(d.stats().bytes_dropped, 0u);
  ASSERT_EQ(frames.size(), sent.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].msgid(), sent[i].at("msgid").get<std::uint32_t>()) << i;
    EXPECT_EQ(frames[i].seq(), sent[i].at("seq").get<int>()) << i;
    EXPECT_EQ(frames[i].sysid(), 255);
    EXPECT_EQ(frames[i].compid(), 190);
  }
  auto field = [&](std::size_t i, const char* name) { return sent[i].at("fields").at(name).get<double>(); };
  link::Heartbeat hb;
  ASSERT_TRUE(link::decode(frames[0], hb));
  EXPECT_EQ(hb.type, 6);
  EXPECT_EQ(hb.mavlink_version, 3);
  link::ParamSet ps;
  ASSERT_TRUE(link::decode(frames[1], ps));
  EXPECT_TRUE(link::text_equals(ps.param_id, "HV_KP"));
  EXPECT_EQ(ps.param_value, static_cast<float>(field(1, "param_value")));
  link::ParamRequestRead pr;
  ASSERT_TRUE(link::decode(frames[2], pr));
  EXPECT_TRUE(link::text_equals(pr.param_id, "YAW_KI"));
  EXPECT_EQ(pr.param_index, -1);
  link::CommandLong arm, mode;
  ASSERT_TRUE(link::decode(frames[4], arm));
  ASSERT_TRUE(link::decode(frames[5], mode));
  EXPECT_EQ(arm.command, link::mav_cmd_component_arm_disarm);
  EXPECT_EQ(arm.param[0], 1.0f);
  EXPECT_EQ(mode.command, link::mav_cmd_do_set_mode);
  EXPECT_EQ(mode.param[1], 4.0f);
  link::ManualControl mc;
  ASSERT_TRUE(link::decode(frames[6], mc));
  EXPECT_EQ(mc.z, 300);
  EXPECT_EQ(mc.r, 200);
  link::SetPositionTargetLocalNed sp;
  ASSERT_TRUE(link::decode(frames[7], sp));
  EXPECT_EQ(sp.z, static_cast<float>(field(7, "z")));
  EXPECT_EQ(sp.yaw, static_cast<float>(field(7, "yaw")));
  EXPECT_EQ(sp.type_mask, 0x09FB);

  // The simulated vehicle acts on them: PARAM_SET answered, arming and the mode taken.
  SimTransport t({});
  Station st(t);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  st.send_raw(bytes.data(), bytes.size());
  st.run_for(1.5);
  ASSERT_EQ(st.vehicle().params.count("HV_KP"), 1u) << "the PARAM_SET's echo";
  EXPECT_EQ(st.vehicle().params.at("HV_KP"), 420.0f);
  EXPECT_TRUE(st.vehicle().armed());
  EXPECT_EQ(st.vehicle().mode(), link::Mode::depth_heading_hold);
}

}  // namespace
}  // namespace microrov::station
