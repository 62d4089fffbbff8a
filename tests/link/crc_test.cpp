#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "microrov/link/crc.hpp"
#include "microrov/link/messages.hpp"

// Inside microrov so that link:: is the library, not POSIX link().
namespace microrov {

namespace {

uint16_t crc_of(const std::string& s, uint16_t crc = link::crc_init) {
  for (const char c : s) crc = link::crc_accumulate(static_cast<uint8_t>(c), crc);
  return crc;
}

// The generator's CRC_EXTRA: the message name and its base fields (type, name, array length) in
// wire order, folded to one byte. Recomputing it here ties the constants in messages.hpp to the
// field lists below, which are common.xml's in wire order.
struct Field {
  const char* type;
  const char* name;
  uint8_t array_length;
};

uint8_t crc_extra(const char* message, const std::vector<Field>& fields) {
  uint16_t crc = crc_of(std::string(message) + " ");
  for (const Field& f : fields) {
    crc = crc_of(std::string(f.type) + " ", crc);
    crc = crc_of(std::string(f.name) + " ", crc);
    if (f.array_length != 0) crc = link::crc_accumulate(f.array_length, crc);
  }
  return static_cast<uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

// The same from a declaration in messages.hpp, through its for_each_field: the published byte
// comes out only when its base fields are common.xml's, in wire order. Member names are
// common.xml's but for numbered fields kept as an array: servo_raw[8] is servo1_raw ...
// servo8_raw, param[7] param1 ... param7 (the number goes before the first '_', or last).
template <typename Msg>
uint8_t declared_crc_extra(const char* message) {
  struct Declared {
    std::string type, name;
    uint8_t array_length;
  };
  std::vector<Declared> declared;
  Msg::for_each_field([&](const char* type, const char* name, uint8_t, bool extension) {
    if (extension) return;  // not in CRC_EXTRA
    const std::string t = type;
    const std::size_t bracket = t.find('[');
    if (bracket == std::string::npos) {
      declared.push_back({t, name, 0});
      return;
    }
    const std::string element = t.substr(0, bracket);
    const int n = std::stoi(t.substr(bracket + 1));
    if (element == "char") {
      declared.push_back({element, name, static_cast<uint8_t>(n)});
      return;
    }
    const std::string base = name;
    const std::size_t at = std::min(base.find('_'), base.size());
    for (int i = 1; i <= n; ++i) declared.push_back({element, base.substr(0, at) + std::to_string(i) + base.substr(at), 0});
  });
  std::vector<Field> fields;
  for (const Declared& d : declared) fields.push_back({d.type.c_str(), d.name.c_str(), d.array_length});
  return crc_extra(message, fields);
}

template <typename Msg>
void expect_declared_crc_extra(const char* message) {
  EXPECT_EQ(declared_crc_extra<Msg>(message), Msg::crc_extra) << message;
}

}  // namespace

TEST(Crc, MatchesTheCatalogueCheckValue) {
  // CRC-16/MCRF4XX in the CRC catalogue: check = 0x6F91.
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(link::crc_calculate(check, sizeof check), 0x6F91);
  EXPECT_EQ(link::crc_calculate(check, 0), link::crc_init);
}

TEST(Crc, IsUsableAtCompileTime) {
  constexpr uint8_t one[] = {0x00};
  static_assert(link::crc_calculate(one, 1) == link::crc_accumulate(0x00, 0xFFFF), "constexpr");
  SUCCEED();
}

TEST(Crc, AccumulatesInPieces) {
  const uint8_t data[] = {0xFD, 0x09, 0x00, 0x00, 0x00, 0x01, 0x01};
  EXPECT_EQ(link::crc_calculate(data + 3, 4, link::crc_calculate(data, 3)), link::crc_calculate(data, 7));
}

TEST(Crc, ExtraBytesFollowFromTheMessageDefinitions) {
  EXPECT_EQ(crc_extra("HEARTBEAT", {{"uint32_t", "custom_mode", 0}, {"uint8_t", "type", 0},
                                    {"uint8_t", "autopilot", 0}, {"uint8_t", "base_mode", 0},
                                    {"uint8_t", "system_status", 0}, {"uint8_t", "mavlink_version", 0}}),
            link::Heartbeat::crc_extra);
  EXPECT_EQ(crc_extra("PARAM_REQUEST_READ", {{"int16_t", "param_index", 0}, {"uint8_t", "target_system", 0},
                                             {"uint8_t", "target_component", 0}, {"char", "param_id", 16}}),
            link::ParamRequestRead::crc_extra);
  EXPECT_EQ(crc_extra("PARAM_REQUEST_LIST", {{"uint8_t", "target_system", 0}, {"uint8_t", "target_component", 0}}),
            link::ParamRequestList::crc_extra);
  EXPECT_EQ(crc_extra("PARAM_VALUE", {{"float", "param_value", 0}, {"uint16_t", "param_count", 0},
                                      {"uint16_t", "param_index", 0}, {"char", "param_id", 16},
                                      {"uint8_t", "param_type", 0}}),
            link::ParamValue::crc_extra);
  EXPECT_EQ(crc_extra("PARAM_SET", {{"float", "param_value", 0}, {"uint8_t", "target_system", 0},
                                    {"uint8_t", "target_component", 0}, {"char", "param_id", 16},
                                    {"uint8_t", "param_type", 0}}),
            link::ParamSet::crc_extra);
  EXPECT_EQ(crc_extra("SCALED_PRESSURE", {{"uint32_t", "time_boot_ms", 0}, {"float", "press_abs", 0},
                                          {"float", "press_diff", 0}, {"int16_t", "temperature", 0}}),
            link::ScaledPressure::crc_extra);
  EXPECT_EQ(crc_extra("ATTITUDE", {{"uint32_t", "time_boot_ms", 0}, {"float", "roll", 0}, {"float", "pitch", 0},
                                   {"float", "yaw", 0}, {"float", "rollspeed", 0}, {"float", "pitchspeed", 0},
                                   {"float", "yawspeed", 0}}),
            link::Attitude::crc_extra);
  EXPECT_EQ(crc_extra("LOCAL_POSITION_NED", {{"uint32_t", "time_boot_ms", 0}, {"float", "x", 0}, {"float", "y", 0},
                                             {"float", "z", 0}, {"float", "vx", 0}, {"float", "vy", 0},
                                             {"float", "vz", 0}}),
            link::LocalPositionNed::crc_extra);
  EXPECT_EQ(crc_extra("SERVO_OUTPUT_RAW", {{"uint32_t", "time_usec", 0}, {"uint16_t", "servo1_raw", 0},
                                           {"uint16_t", "servo2_raw", 0}, {"uint16_t", "servo3_raw", 0},
                                           {"uint16_t", "servo4_raw", 0}, {"uint16_t", "servo5_raw", 0},
                                           {"uint16_t", "servo6_raw", 0}, {"uint16_t", "servo7_raw", 0},
                                           {"uint16_t", "servo8_raw", 0}, {"uint8_t", "port", 0}}),
            link::ServoOutputRaw::crc_extra);
  EXPECT_EQ(crc_extra("MANUAL_CONTROL", {{"int16_t", "x", 0}, {"int16_t", "y", 0}, {"int16_t", "z", 0},
                                         {"int16_t", "r", 0}, {"uint16_t", "buttons", 0}, {"uint8_t", "target", 0}}),
            link::ManualControl::crc_extra);
  EXPECT_EQ(crc_extra("COMMAND_LONG", {{"float", "param1", 0}, {"float", "param2", 0}, {"float", "param3", 0},
                                       {"float", "param4", 0}, {"float", "param5", 0}, {"float", "param6", 0},
                                       {"float", "param7", 0}, {"uint16_t", "command", 0},
                                       {"uint8_t", "target_system", 0}, {"uint8_t", "target_component", 0},
                                       {"uint8_t", "confirmation", 0}}),
            link::CommandLong::crc_extra);
  EXPECT_EQ(crc_extra("COMMAND_ACK", {{"uint16_t", "command", 0}, {"uint8_t", "result", 0}}),
            link::CommandAck::crc_extra);
  EXPECT_EQ(crc_extra("SET_POSITION_TARGET_LOCAL_NED",
                      {{"uint32_t", "time_boot_ms", 0}, {"float", "x", 0}, {"float", "y", 0}, {"float", "z", 0},
                       {"float", "vx", 0}, {"float", "vy", 0}, {"float", "vz", 0}, {"float", "afx", 0},
                       {"float", "afy", 0}, {"float", "afz", 0}, {"float", "yaw", 0}, {"float", "yaw_rate", 0},
                       {"uint16_t", "type_mask", 0}, {"uint8_t", "target_system", 0},
                       {"uint8_t", "target_component", 0}, {"uint8_t", "coordinate_frame", 0}}),
            link::SetPositionTargetLocalNed::crc_extra);
  EXPECT_EQ(crc_extra("NAMED_VALUE_FLOAT",
                      {{"uint32_t", "time_boot_ms", 0}, {"float", "value", 0}, {"char", "name", 10}}),
            link::NamedValueFloat::crc_extra);
  EXPECT_EQ(crc_extra("STATUSTEXT", {{"uint8_t", "severity", 0}, {"char", "text", 50}}),
            link::Statustext::crc_extra);
}

TEST(Crc, ExtraBytesFollowFromTheDeclarations) {
  expect_declared_crc_extra<link::Heartbeat>("HEARTBEAT");
  expect_declared_crc_extra<link::ParamRequestRead>("PARAM_REQUEST_READ");
  expect_declared_crc_extra<link::ParamRequestList>("PARAM_REQUEST_LIST");
  expect_declared_crc_extra<link::ParamValue>("PARAM_VALUE");
  expect_declared_crc_extra<link::ParamSet>("PARAM_SET");
  expect_declared_crc_extra<link::ScaledPressure>("SCALED_PRESSURE");
  expect_declared_crc_extra<link::Attitude>("ATTITUDE");
  expect_declared_crc_extra<link::LocalPositionNed>("LOCAL_POSITION_NED");
  expect_declared_crc_extra<link::ServoOutputRaw>("SERVO_OUTPUT_RAW");
  expect_declared_crc_extra<link::ManualControl>("MANUAL_CONTROL");
  expect_declared_crc_extra<link::CommandLong>("COMMAND_LONG");
  expect_declared_crc_extra<link::CommandAck>("COMMAND_ACK");
  expect_declared_crc_extra<link::SetPositionTargetLocalNed>("SET_POSITION_TARGET_LOCAL_NED");
  expect_declared_crc_extra<link::NamedValueFloat>("NAMED_VALUE_FLOAT");
  expect_declared_crc_extra<link::Statustext>("STATUSTEXT");
}

TEST(Crc, ExtraBytesAreThePublishedOnes) {
  // common.xml as generated (c_library_v2 MAVLINK_MESSAGE_CRCS, pymavlink, node-mavlink).
  EXPECT_EQ(link::Heartbeat::crc_extra, 50);
  EXPECT_EQ(link::ParamRequestRead::crc_extra, 214);
  EXPECT_EQ(link::ParamRequestList::crc_extra, 159);
  EXPECT_EQ(link::ParamValue::crc_extra, 220);
  EXPECT_EQ(link::ParamSet::crc_extra, 168);
  EXPECT_EQ(link::ScaledPressure::crc_extra, 115);
  EXPECT_EQ(link::Attitude::crc_extra, 39);
  EXPECT_EQ(link::LocalPositionNed::crc_extra, 185);
  EXPECT_EQ(link::ServoOutputRaw::crc_extra, 222);
  EXPECT_EQ(link::ManualControl::crc_extra, 243);
  EXPECT_EQ(link::CommandLong::crc_extra, 152);
  EXPECT_EQ(link::CommandAck::crc_extra, 143);
  EXPECT_EQ(link::SetPositionTargetLocalNed::crc_extra, 143);
  EXPECT_EQ(link::NamedValueFloat::crc_extra, 170);
  EXPECT_EQ(link::Statustext::crc_extra, 83);
}

}  // namespace microrov
