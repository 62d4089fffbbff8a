#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "link_test_support.hpp"
#include "microrov/link/link.hpp"
#include "reference_frames.hpp"

// Inside microrov so that link:: is the library, not POSIX link().
namespace microrov {
using link_test::Bytes;
using link_test::bytes;
using link_test::frame_of;

namespace {

// Decodes a reference frame through the decoder and unpacks it.
template <typename Msg, std::size_t N>
Msg decode_reference(const uint8_t (&frame)[N]) {
  link::Decoder d;
  Msg out;
  int got = 0;
  d.push(frame, N, [&](const link::Frame& f) { got += link::decode(f, out) ? 1 : 0; });
  EXPECT_EQ(got, 1);
  return out;
}

}  // namespace

// ---- the reference frames (reference_frames.py; same values, seq = position in its list) ----

TEST(ReferenceFrames, Heartbeat) {
  const link::Heartbeat m = link::vehicle_heartbeat(link::Mode::heading_hold);
  EXPECT_EQ(frame_of(m, 0), bytes(reference::kHeartbeat));
  const auto d = decode_reference<link::Heartbeat>(reference::kHeartbeat);
  EXPECT_EQ(d.custom_mode, 3u);
  EXPECT_EQ(d.type, link::mav_type_submarine);
  EXPECT_EQ(d.autopilot, link::mav_autopilot_generic);
  EXPECT_EQ(d.base_mode, 129);
  EXPECT_EQ(d.system_status, link::mav_state_active);
  EXPECT_EQ(d.mavlink_version, 3);
}

TEST(ReferenceFrames, ParamRequestRead) {
  link::ParamRequestRead m;
  m.target_system = 1;
  m.target_component = 1;
  link::set_text(m.param_id, "DEPTH_KP");
  m.param_index = -1;
  EXPECT_EQ(frame_of(m, 1), bytes(reference::kParamRequestRead));
  const auto d = decode_reference<link::ParamRequestRead>(reference::kParamRequestRead);
  EXPECT_EQ(d.param_index, -1);
  EXPECT_EQ(d.target_system, 1);
  EXPECT_EQ(d.target_component, 1);
  EXPECT_TRUE(link::text_equals(d.param_id, "DEPTH_KP"));
}

TEST(ReferenceFrames, ParamRequestList) {
  link::ParamRequestList m;
  m.target_system = 1;
  m.target_component = 1;
  EXPECT_EQ(frame_of(m, 2), bytes(reference::kParamRequestList));
  const auto d = decode_reference<link::ParamRequestList>(reference::kParamRequestList);
  EXPECT_EQ(d.target_system, 1);
  EXPECT_EQ(d.target_component, 1);
}

TEST(ReferenceFrames, ParamValueWithASixteenCharacterId) {
  link::ParamValue m;
  link::set_text(m.param_id, "HEAVE_KI_LONGNAM");
  m.param_value = 104.5f;
  m.param_type = link::mav_param_type_real32;
  m.param_count = 12;
  m.param_index = 3;
  EXPECT_EQ(frame_of(m, 3), bytes(reference::kParamValue));
  const auto d = decode_reference<link::ParamValue>(reference::kParamValue);
  EXPECT_EQ(link::text_length(d.param_id), 16u);  // no NUL on the wire
  EXPECT_TRUE(link::text_equals(d.param_id, "HEAVE_KI_LONGNAM"));
  EXPECT_FALSE(link::text_equals(d.param_id, "HEAVE_KI_LONGNA"));
  EXPECT_FALSE(link::text_equals(d.param_id, "HEAVE_KI_LONGNAME"));
  EXPECT_EQ(d.param_value, 104.5f);
  EXPECT_EQ(d.param_type, 9);
  EXPECT_EQ(d.param_count, 12);
  EXPECT_EQ(d.param_index, 3);
}

TEST(ReferenceFrames, ParamSet) {
  link::ParamSet m;
  m.target_system = 1;
  m.target_component = 1;
  link::set_text(m.param_id, "YAW_KP");
  m.param_value = 270.0f;
  EXPECT_EQ(frame_of(m, 4), bytes(reference::kParamSet));
  const auto d = decode_reference<link::ParamSet>(reference::kParamSet);
  EXPECT_TRUE(link::text_equals(d.param_id, "YAW_KP"));
  EXPECT_EQ(d.param_value, 270.0f);
  EXPECT_EQ(d.param_type, link::mav_param_type_real32);
}

TEST(ReferenceFrames, ScaledPressureWithItsExtension) {
  link::ScaledPressure m;
  m.time_boot_ms = 123456;
  m.press_abs = 1113.25f;
  m.press_diff = -0.5f;
  m.temperature = 1875;
  m.temperature_press_diff = -12;
  EXPECT_EQ(frame_of(m, 5), bytes(reference::kScaledPressure));
  const auto d = decode_reference<link::ScaledPressure>(reference::kScaledPressure);
  EXPECT_EQ(d.time_boot_ms, 123456u);
  EXPECT_EQ(d.press_abs, 1113.25f);
  EXPECT_EQ(d.press_diff, -0.5f);
  EXPECT_EQ(d.temperature, 1875);
  EXPECT_EQ(d.temperature_press_diff, -12);
}

TEST(ReferenceFrames, Attitude) {
  link::Attitude m;
  m.time_boot_ms = 1000;
  m.roll = 0.01f;
  m.pitch = -0.02f;
  m.yaw = 1.5707964f;
  m.rollspeed = 0.001f;
  m.pitchspeed = -0.002f;
  m.yawspeed = 0.25f;
  EXPECT_EQ(frame_of(m, 6), bytes(reference::kAttitude));
  const auto d = decode_reference<link::Attitude>(reference::kAttitude);
  EXPECT_EQ(d.time_boot_ms, 1000u);
  EXPECT_EQ(d.roll, 0.01f);
  EXPECT_EQ(d.pitch, -0.02f);
  EXPECT_EQ(d.yaw, 1.5707964f);
  EXPECT_EQ(d.rollspeed, 0.001f);
  EXPECT_EQ(d.pitchspeed, -0.002f);
  EXPECT_EQ(d.yawspeed, 0.25f);
}

TEST(ReferenceFrames, LocalPositionNed) {
  link::LocalPositionNed m;
  m.time_boot_ms = 2000;
  m.z = 1.25f;
  m.vz = -0.1f;
  EXPECT_EQ(frame_of(m, 7), bytes(reference::kLocalPositionNed));
  const auto d = decode_reference<link::LocalPositionNed>(reference::kLocalPositionNed);
  EXPECT_EQ(d.time_boot_ms, 2000u);
  EXPECT_EQ(d.x, 0.0f);
  EXPECT_EQ(d.z, 1.25f);
  EXPECT_EQ(d.vz, -0.1f);
}

TEST(ReferenceFrames, ServoOutputRawTruncatedAfterTheThirdServo) {
  link::ServoOutputRaw m;
  m.time_usec = 5000000;
  m.servo_raw[0] = 1500;
  m.servo_raw[1] = 1600;
  m.servo_raw[2] = 1400;
  const Bytes f = frame_of(m, 8);
  EXPECT_EQ(f, bytes(reference::kServoOutputRaw));
  EXPECT_EQ(f[1], 10);  // servo4..8 and port are zero: not sent
  const auto d = decode_reference<link::ServoOutputRaw>(reference::kServoOutputRaw);
  EXPECT_EQ(d.time_usec, 5000000u);
  EXPECT_EQ(d.servo_raw[0], 1500);
  EXPECT_EQ(d.servo_raw[1], 1600);
  EXPECT_EQ(d.servo_raw[2], 1400);
  for (int i = 3; i < 8; ++i) EXPECT_EQ(d.servo_raw[i], 0);
  EXPECT_EQ(d.port, 0);
}

TEST(ReferenceFrames, ManualControl) {
  link::ManualControl m;
  m.target = 1;
  m.x = 500;
  m.y = -200;
  m.z = 700;
  m.r = -1000;
  m.buttons = 3;
  EXPECT_EQ(frame_of(m, 9), bytes(reference::kManualControl));
  const auto d = decode_reference<link::ManualControl>(reference::kManualControl);
  EXPECT_EQ(d.x, 500);
  EXPECT_EQ(d.y, -200);
  EXPECT_EQ(d.z, 700);
  EXPECT_EQ(d.r, -1000);
  EXPECT_EQ(d.buttons, 3);
  EXPECT_EQ(d.target, 1);
}

TEST(ReferenceFrames, CommandLong) {
  link::CommandLong m;
  m.target_system = 1;
  m.target_component = 1;
  m.command = link::mav_cmd_component_arm_disarm;
  m.param[0] = 1.0f;
  m.param[1] = 2.5f;
  m.param[2] = -3.0f;
  m.param[6] = 7.0f;
  const Bytes f = frame_of(m, 10);
  EXPECT_EQ(f, bytes(reference::kCommandLong));
  EXPECT_EQ(f[1], 32);  // confirmation 0 is cut off
  const auto d = decode_reference<link::CommandLong>(reference::kCommandLong);
  EXPECT_EQ(d.command, 400);
  EXPECT_EQ(d.param[0], 1.0f);
  EXPECT_EQ(d.param[1], 2.5f);
  EXPECT_EQ(d.param[2], -3.0f);
  EXPECT_EQ(d.param[3], 0.0f);
  EXPECT_EQ(d.param[6], 7.0f);
  EXPECT_EQ(d.target_system, 1);
  EXPECT_EQ(d.target_component, 1);
  EXPECT_EQ(d.confirmation, 0);
}

TEST(ReferenceFrames, CommandAckWithExtensions) {
  link::CommandAck m;
  m.command = 400;
  m.result = link::mav_result_accepted;
  m.target_system = 255;
  m.target_component = 190;
  EXPECT_EQ(frame_of(m, 11), bytes(reference::kCommandAck));
  const auto d = decode_reference<link::CommandAck>(reference::kCommandAck);
  EXPECT_EQ(d.command, 400);
  EXPECT_EQ(d.result, 0);
  EXPECT_EQ(d.progress, 0);
  EXPECT_EQ(d.result_param2, 0);
  EXPECT_EQ(d.target_system, 255);
  EXPECT_EQ(d.target_component, 190);
}

TEST(ReferenceFrames, SetPositionTargetLocalNedForDepthAndYaw) {
  const link::SetPositionTargetLocalNed m = link::depth_yaw_target(2.0f, 0.785398f, 1, 1, 3000);
  EXPECT_EQ(frame_of(m, 12), bytes(reference::kSetPositionTargetLocalNed));
  const auto d = decode_reference<link::SetPositionTargetLocalNed>(reference::kSetPositionTargetLocalNed);
  EXPECT_EQ(d.time_boot_ms, 3000u);
  EXPECT_EQ(d.z, 2.0f);
  EXPECT_EQ(d.yaw, 0.785398f);
  EXPECT_EQ(d.type_mask, 0x9FB);
  EXPECT_TRUE(d.uses_depth());
  EXPECT_TRUE(d.uses_yaw());
  EXPECT_EQ(d.coordinate_frame, link::mav_frame_local_ned);
  EXPECT_EQ(d.target_system, 1);
  EXPECT_EQ(d.target_component, 1);
}

TEST(ReferenceFrames, NamedValueFloat) {
  link::NamedValueFloat m;
  m.time_boot_ms = 4000;
  link::set_text(m.name, "depth_err");
  m.value = -0.125f;
  EXPECT_EQ(frame_of(m, 13), bytes(reference::kNamedValueFloat));
  const auto d = decode_reference<link::NamedValueFloat>(reference::kNamedValueFloat);
  EXPECT_TRUE(link::text_equals(d.name, "depth_err"));
  EXPECT_EQ(d.value, -0.125f);
}

TEST(ReferenceFrames, Statustext) {
  link::Statustext m;
  m.severity = link::mav_severity_info;
  link::set_text(m.text, "microrov: armed");
  EXPECT_EQ(frame_of(m, 14), bytes(reference::kStatustext));
  const auto d = decode_reference<link::Statustext>(reference::kStatustext);
  EXPECT_EQ(d.severity, 6);
  EXPECT_TRUE(link::text_equals(d.text, "microrov: armed"));
  EXPECT_EQ(d.text_id, 0);
  EXPECT_EQ(d.chunk_seq, 0);
}

// ---- round trips of every message with random field values ----

template <typename Msg>
class MessageRoundTrip : public ::testing::Test {};

using AllMessages =
    ::testing::Types<link::Heartbeat, link::ParamRequestRead, link::ParamRequestList, link::ParamValue,
                     link::ParamSet, link::ScaledPressure, link::Attitude, link::LocalPositionNed,
                     link::ServoOutputRaw, link::ManualControl, link::CommandLong, link::CommandAck,
                     link::SetPositionTargetLocalNed, link::NamedValueFloat, link::Statustext>;
TYPED_TEST_SUITE(MessageRoundTrip, AllMessages);

TYPED_TEST(MessageRoundTrip, EveryFieldSurvivesTheWire) {
  using Msg = TypeParam;
  std::mt19937 rng(Msg::id + 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 200; ++trial) {
    // Random payload bytes become random field values (any float bit pattern included).
    uint8_t payload[Msg::length];
    for (uint8_t& b : payload) b = static_cast<uint8_t>(byte(rng));
    if (trial % 4 == 0)  // and some with zero tails, to exercise truncation
      for (int i = byte(rng) % Msg::length; i < Msg::length; ++i) payload[i] = 0;
    Msg in;
    in.unpack(payload, Msg::length);
    uint8_t expected[Msg::length];
    ASSERT_EQ(in.pack(expected), Msg::length);
    for (int i = 0; i < Msg::length; ++i) ASSERT_EQ(expected[i], payload[i]) << "unpack/pack byte " << i;

    const Bytes frame = frame_of(in, static_cast<uint8_t>(trial), 42, 7);
    link::Decoder d;
    Msg out;
    int got = 0;
    d.push(frame.data(), frame.size(), [&](const link::Frame& f) {
      EXPECT_EQ(f.msgid(), Msg::id);
      EXPECT_EQ(f.seq(), static_cast<uint8_t>(trial));
      EXPECT_EQ(f.sysid(), 42);
      EXPECT_EQ(f.compid(), 7);
      got += link::decode(f, out) ? 1 : 0;
    });
    ASSERT_EQ(got, 1);
    // The decoded message packs to what the sent one did: same field values.
    uint8_t repacked[Msg::length];
    EXPECT_EQ(out.pack(repacked), Msg::length);
    for (int i = 0; i < Msg::length; ++i) ASSERT_EQ(repacked[i], expected[i]) << "byte " << i;
  }
}

TYPED_TEST(MessageRoundTrip, LengthsAndIdsAreConsistent) {
  using Msg = TypeParam;
  EXPECT_GE(Msg::length, Msg::base_length);
  EXPECT_EQ(link::crc_extra_of(Msg::id), Msg::crc_extra);
  // The decoder's lookup gives each message its own CRC_EXTRA and longest wire payload.
  EXPECT_EQ(link::message_check_of(Msg::id).crc_extra, Msg::crc_extra);
  EXPECT_EQ(link::message_check_of(Msg::id).max_length, Msg::max_length);
  EXPECT_GE(Msg::max_length, Msg::length);
  EXPECT_EQ(link::frame_capacity<Msg>(), link::header_len + Msg::length + link::checksum_len);
}

TEST(Messages, IdsAndLengthsAreCommonXmls) {
  EXPECT_EQ(link::Heartbeat::id, 0u);
  EXPECT_EQ(link::Heartbeat::length, 9);
  EXPECT_EQ(link::ParamRequestRead::id, 20u);
  EXPECT_EQ(link::ParamRequestRead::length, 20);
  EXPECT_EQ(link::ParamRequestList::id, 21u);
  EXPECT_EQ(link::ParamRequestList::length, 2);
  EXPECT_EQ(link::ParamValue::id, 22u);
  EXPECT_EQ(link::ParamValue::length, 25);
  EXPECT_EQ(link::ParamSet::id, 23u);
  EXPECT_EQ(link::ParamSet::length, 23);
  EXPECT_EQ(link::ScaledPressure::id, 29u);
  EXPECT_EQ(link::ScaledPressure::base_length, 14);
  EXPECT_EQ(link::ScaledPressure::length, 16);
  EXPECT_EQ(link::Attitude::id, 30u);
  EXPECT_EQ(link::Attitude::length, 28);
  EXPECT_EQ(link::LocalPositionNed::id, 32u);
  EXPECT_EQ(link::LocalPositionNed::length, 28);
  EXPECT_EQ(link::ServoOutputRaw::id, 36u);
  EXPECT_EQ(link::ServoOutputRaw::base_length, 21);
  EXPECT_EQ(link::ManualControl::id, 69u);
  EXPECT_EQ(link::ManualControl::base_length, 11);
  EXPECT_EQ(link::CommandLong::id, 76u);
  EXPECT_EQ(link::CommandLong::length, 33);
  EXPECT_EQ(link::CommandAck::id, 77u);
  EXPECT_EQ(link::CommandAck::base_length, 3);
  EXPECT_EQ(link::CommandAck::length, 10);
  EXPECT_EQ(link::SetPositionTargetLocalNed::id, 84u);
  EXPECT_EQ(link::SetPositionTargetLocalNed::length, 53);
  EXPECT_EQ(link::NamedValueFloat::id, 251u);
  EXPECT_EQ(link::NamedValueFloat::length, 18);
  EXPECT_EQ(link::Statustext::id, 253u);
  EXPECT_EQ(link::Statustext::base_length, 51);
  EXPECT_EQ(link::Statustext::length, 54);
  EXPECT_EQ(link::crc_extra_of(1), -1);  // SYS_STATUS: not in the subset
  EXPECT_EQ(link::crc_extra_of(0x10000 + 30), -1);
}

// ---- truncation and zero extension ----

TEST(Truncation, AnAllZeroPayloadKeepsOneByte) {
  const Bytes f = frame_of(link::ParamRequestList{});
  ASSERT_EQ(f.size(), link::header_len + 1u + link::checksum_len);
  EXPECT_EQ(f[1], 1);
  EXPECT_EQ(f[10], 0);
  link::Decoder d;
  EXPECT_EQ(link_test::decode_all(d, f).size(), 1u);
}

TEST(Truncation, OnlyTrailingZerosGo) {
  link::Attitude a;
  a.time_boot_ms = 0;  // leading zeros stay
  a.pitch = 1.0f;      // bytes 8..11; yaw and the rates are zero
  const Bytes f = frame_of(a);
  EXPECT_EQ(f[1], 12);
  EXPECT_EQ(f[10], 0);
}

TEST(ZeroExtension, ShortPayloadsReadAsZeros) {
  // A sender with all fields past time_boot_ms zero sends 4 bytes; the rest reads as 0.
  link::Attitude a;
  a.roll = 3.0f;  // stale values are overwritten
  const uint8_t payload[] = {0x10, 0x27, 0x00, 0x00};
  a.unpack(payload, sizeof payload);
  EXPECT_EQ(a.time_boot_ms, 10000u);
  EXPECT_EQ(a.roll, 0.0f);
  EXPECT_EQ(a.yawspeed, 0.0f);

  link::ParamValue p;
  link::set_text(p.param_id, "STALE");
  p.unpack(payload, 0);
  EXPECT_EQ(link::text_length(p.param_id), 0u);
  EXPECT_EQ(p.param_type, 0);
}

TEST(ZeroExtension, FieldsCutMidwayKeepTheirLowBytes) {
  const uint8_t payload[] = {0x34, 0x12, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x56};  // 11 of 11
  link::ManualControl m;
  m.unpack(payload, 1);
  EXPECT_EQ(m.x, 0x34);
  m.unpack(payload, sizeof payload);
  EXPECT_EQ(m.x, 0x1234);
  EXPECT_EQ(m.target, 0x56);
}

TEST(ZeroExtension, ExtensionsWeDoNotModelAreIgnored) {
  // A full 37-byte SERVO_OUTPUT_RAW (servo9..16 set) from a newer sender.
  Bytes payload(37, 0);
  payload[4] = 0xDC;  // servo1 1500
  payload[5] = 0x05;
  payload[20] = 2;  // port
  for (int i = 21; i < 37; ++i) payload[i] = 0x11;
  const Bytes f = link_test::raw_frame(link::ServoOutputRaw::id, link::ServoOutputRaw::crc_extra, payload);
  link::Decoder d;
  link::ServoOutputRaw s;
  int got = 0;
  d.push(f.data(), f.size(), [&](const link::Frame& fr) { got += link::decode(fr, s) ? 1 : 0; });
  ASSERT_EQ(got, 1);
  EXPECT_EQ(s.servo_raw[0], 1500);
  EXPECT_EQ(s.port, 2);

  // An older STATUSTEXT without the id/chunk_seq extensions.
  link::Statustext t;
  t.text_id = 9;
  const uint8_t old[] = {4, 'h', 'i'};
  t.unpack(old, sizeof old);
  EXPECT_EQ(t.severity, 4);
  EXPECT_TRUE(link::text_equals(t.text, "hi"));
  EXPECT_EQ(t.text_id, 0);
}

// ---- floats, texts, the heartbeat, the sender ----

TEST(Wire, FloatsAreCopiedBitForBit) {
  const float values[] = {0.0f, -0.0f, 1.0f, -2.5f, std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::denorm_min(),
                          std::numeric_limits<float>::max(), std::numeric_limits<float>::quiet_NaN()};
  for (const float v : values) {
    uint8_t b[4];
    link::put_float(b, v);
    const uint32_t bits = link::float_bits(v);
    EXPECT_EQ(b[0], bits & 0xFF);
    EXPECT_EQ(b[3], bits >> 24);
    EXPECT_EQ(link::float_bits(link::PayloadReader(b, 4).f32(0)), bits);
  }
  EXPECT_EQ(link::float_bits(1.0f), 0x3F800000u);
  EXPECT_EQ(link::float_bits(-0.0f), 0x80000000u);
  EXPECT_TRUE(std::signbit(link::bits_float(0x80000000u)));
}

TEST(Wire, IntegersAreLittleEndian) {
  uint8_t b[4];
  link::put_u32(b, 0x12345678u);
  EXPECT_EQ(b[0], 0x78);
  EXPECT_EQ(b[3], 0x12);
  link::put_i16(b, -2);
  EXPECT_EQ(b[0], 0xFE);
  EXPECT_EQ(b[1], 0xFF);
  EXPECT_EQ(link::PayloadReader(b, 2).i16(0), -2);
  link::put_i32(b, -100000);
  EXPECT_EQ(link::PayloadReader(b, 4).i32(0), -100000);
}

TEST(Text, SetCutsAndPads) {
  char id[16];
  link::set_text(id, "A_NAME_LONGER_THAN_SIXTEEN");
  EXPECT_EQ(link::text_length(id), 16u);
  EXPECT_TRUE(link::text_equals(id, "A_NAME_LONGER_TH"));
  link::set_text(id, "KP");
  EXPECT_EQ(link::text_length(id), 2u);
  for (int i = 2; i < 16; ++i) EXPECT_EQ(id[i], '\0');
  link::set_text(id, nullptr);
  EXPECT_EQ(link::text_length(id), 0u);
  EXPECT_TRUE(link::text_equals(id, ""));
}

TEST(Text, CopyTerminates) {
  char id[16];
  link::set_text(id, "HEAVE_KI_LONGNAM");
  char out[17];
  EXPECT_EQ(link::copy_text(out, sizeof out, id), 16u);
  EXPECT_STREQ(out, "HEAVE_KI_LONGNAM");
  char small[5];
  EXPECT_EQ(link::copy_text(small, sizeof small, id), 4u);
  EXPECT_STREQ(small, "HEAV");
}

TEST(Heartbeat, CarriesTheModeAndTheArmedFlag) {
  const link::Mode modes[] = {link::Mode::disarmed,     link::Mode::manual,
                              link::Mode::depth_hold,   link::Mode::heading_hold,
                              link::Mode::depth_heading_hold, link::Mode::experiment};
  for (const link::Mode m : modes) {
    const link::Heartbeat h = link::vehicle_heartbeat(m);
    EXPECT_EQ(h.type, 12);
    EXPECT_EQ(h.autopilot, 0);
    EXPECT_EQ(h.mavlink_version, 3);
    EXPECT_TRUE(h.base_mode & link::mav_mode_flag_custom_mode_enabled);
    EXPECT_EQ(h.armed(), m != link::Mode::disarmed);
    EXPECT_EQ(h.system_status, m == link::Mode::disarmed ? link::mav_state_standby : link::mav_state_active);
    link::Mode back = link::Mode::experiment;
    ASSERT_TRUE(h.mode(back));
    EXPECT_EQ(back, m);
  }
  EXPECT_EQ(link::vehicle_heartbeat(link::Mode::manual, link::mav_state_critical).system_status,
            link::mav_state_critical);
}

TEST(Heartbeat, ForeignModesAreNotOurs) {
  link::Heartbeat h;
  link::Mode m = link::Mode::manual;
  h.base_mode = link::mav_mode_flag_safety_armed;  // custom mode not enabled
  EXPECT_FALSE(h.mode(m));
  h.base_mode = link::mav_mode_flag_custom_mode_enabled;
  h.custom_mode = 19;  // e.g. ArduSub MANUAL
  EXPECT_FALSE(h.mode(m));
  EXPECT_EQ(m, link::Mode::manual);
}

TEST(PositionTarget, TypeMaskSelectsDepthAndYaw) {
  link::SetPositionTargetLocalNed t = link::depth_yaw_target(1.5f, 0.5f, 1, 1, 0);
  EXPECT_EQ(t.type_mask, 0x09FB);
  t.type_mask = static_cast<uint16_t>(t.type_mask | link::position_target_yaw_ignore);
  EXPECT_TRUE(t.uses_depth());
  EXPECT_FALSE(t.uses_yaw());
  t.type_mask = static_cast<uint16_t>(t.type_mask | link::position_target_z_ignore);
  EXPECT_FALSE(t.uses_depth());
}

TEST(Sender, NumbersFramesAndWraps) {
  link::Sender tx(7, 191);
  uint8_t buf[link::frame_capacity<link::Heartbeat>()];
  for (int i = 0; i < 300; ++i) {
    ASSERT_EQ(tx.next_seq(), static_cast<uint8_t>(i));
    const uint16_t n = tx.encode(buf, link::vehicle_heartbeat(link::Mode::manual));
    ASSERT_EQ(n, 21);
    EXPECT_EQ(buf[4], static_cast<uint8_t>(i));
    EXPECT_EQ(buf[5], 7);
    EXPECT_EQ(buf[6], 191);
  }
}

TEST(Sender, EncodesRawPayloads) {
  // SYS_STATUS (id 1, CRC_EXTRA 124) is not modelled, but can still be sent.
  link::Sender tx(1, 1);
  uint8_t payload[31] = {};
  payload[0] = 0xFF;
  uint8_t buf[link::header_len + 31 + link::checksum_len];
  const uint16_t n = tx.encode_raw(buf, 1, 124, payload, sizeof payload);
  EXPECT_EQ(n, link::header_len + 1 + link::checksum_len);
  EXPECT_EQ(buf[7], 1);
  EXPECT_EQ(tx.next_seq(), 1);
}

}  // namespace microrov
