// The subset of MAVLink common.xml messages the vehicle and the station exchange, written by hand
// from the definitions (see docs/link.md for the table and where the constants were checked).
// Freestanding C++14.
//
// Each struct carries id, crc_extra, length (bytes pack() writes: base fields plus the extension
// fields modelled here) and base_length (without extensions). pack(payload) writes the fields in
// wire order — base fields sorted by type size, largest first, extensions last — and returns
// length; unpack(payload, len) reads them back, zero-extending short payloads and ignoring
// extension bytes not modelled. Frame with encode()/Sender and decode() from frame.hpp.
#ifndef MICROROV_LINK_MESSAGES_HPP
#define MICROROV_LINK_MESSAGES_HPP

#include <stdint.h>

#include "microrov/link/frame.hpp"
#include "microrov/link/wire.hpp"

namespace microrov {
namespace link {

template <uint32_t Id, uint8_t CrcExtra, uint8_t Length, uint8_t BaseLength>
struct MessageInfo {
  static constexpr uint32_t id = Id;
  static constexpr uint8_t crc_extra = CrcExtra;
  static constexpr uint8_t length = Length;
  static constexpr uint8_t base_length = BaseLength;
};
#if __cplusplus < 201703L
// C++14 needs namespace-scope definitions once a constant is bound to a reference.
template <uint32_t I, uint8_t C, uint8_t L, uint8_t B>
constexpr uint32_t MessageInfo<I, C, L, B>::id;
template <uint32_t I, uint8_t C, uint8_t L, uint8_t B>
constexpr uint8_t MessageInfo<I, C, L, B>::crc_extra;
template <uint32_t I, uint8_t C, uint8_t L, uint8_t B>
constexpr uint8_t MessageInfo<I, C, L, B>::length;
template <uint32_t I, uint8_t C, uint8_t L, uint8_t B>
constexpr uint8_t MessageInfo<I, C, L, B>::base_length;
#endif

// ---- enum values from common.xml / minimal.xml used here ----
constexpr uint8_t mav_type_submarine = 12;
constexpr uint8_t mav_autopilot_generic = 0;  // not ARDUPILOTMEGA: custom_mode is ours, not ArduSub's
constexpr uint8_t mav_mode_flag_custom_mode_enabled = 1;
constexpr uint8_t mav_mode_flag_safety_armed = 128;
constexpr uint8_t mav_state_boot = 1;
constexpr uint8_t mav_state_standby = 3;
constexpr uint8_t mav_state_active = 4;
constexpr uint8_t mav_state_critical = 5;
constexpr uint8_t mav_state_emergency = 6;
constexpr uint8_t mavlink_protocol_version = 3;  // HEARTBEAT.mavlink_version, fixed by the protocol

constexpr uint8_t mav_param_type_real32 = 9;
constexpr uint8_t mav_param_type_int32 = 6;
constexpr uint8_t mav_param_type_uint8 = 1;

constexpr uint16_t mav_cmd_do_set_mode = 176;
constexpr uint16_t mav_cmd_preflight_reboot_shutdown = 246;
constexpr uint16_t mav_cmd_component_arm_disarm = 400;
constexpr uint16_t mav_cmd_set_message_interval = 511;
constexpr uint16_t mav_cmd_request_message = 512;

constexpr uint8_t mav_result_accepted = 0;
constexpr uint8_t mav_result_temporarily_rejected = 1;
constexpr uint8_t mav_result_denied = 2;
constexpr uint8_t mav_result_unsupported = 3;
constexpr uint8_t mav_result_failed = 4;
constexpr uint8_t mav_result_in_progress = 5;

constexpr uint8_t mav_severity_emergency = 0;
constexpr uint8_t mav_severity_critical = 2;
constexpr uint8_t mav_severity_error = 3;
constexpr uint8_t mav_severity_warning = 4;
constexpr uint8_t mav_severity_notice = 5;
constexpr uint8_t mav_severity_info = 6;
constexpr uint8_t mav_severity_debug = 7;

constexpr uint8_t mav_frame_local_ned = 1;

// POSITION_TARGET_TYPEMASK: a set bit means "ignore this setpoint".
constexpr uint16_t position_target_x_ignore = 1;
constexpr uint16_t position_target_y_ignore = 2;
constexpr uint16_t position_target_z_ignore = 4;
constexpr uint16_t position_target_vx_ignore = 8;
constexpr uint16_t position_target_vy_ignore = 16;
constexpr uint16_t position_target_vz_ignore = 32;
constexpr uint16_t position_target_ax_ignore = 64;
constexpr uint16_t position_target_ay_ignore = 128;
constexpr uint16_t position_target_az_ignore = 256;
constexpr uint16_t position_target_force_set = 512;
constexpr uint16_t position_target_yaw_ignore = 1024;
constexpr uint16_t position_target_yaw_rate_ignore = 2048;
// Only z (depth, NED: positive down) and yaw are used.
constexpr uint16_t position_target_depth_yaw_only =
    position_target_x_ignore | position_target_y_ignore | position_target_vx_ignore | position_target_vy_ignore |
    position_target_vz_ignore | position_target_ax_ignore | position_target_ay_ignore | position_target_az_ignore |
    position_target_yaw_rate_ignore;

// HEARTBEAT.custom_mode of the vehicle (base_mode has CUSTOM_MODE_ENABLED set).
enum class Mode : uint8_t {
  disarmed = 0,
  manual = 1,
  depth_hold = 2,
  heading_hold = 3,
  depth_heading_hold = 4,
  experiment = 5,  // scripted identification input
};
constexpr uint8_t mode_count = 6;

// ---- messages ----

struct Heartbeat : MessageInfo<0, 50, 9, 9> {
  uint32_t custom_mode = 0;
  uint8_t type = mav_type_submarine;
  uint8_t autopilot = mav_autopilot_generic;
  uint8_t base_mode = 0;
  uint8_t system_status = mav_state_standby;
  uint8_t mavlink_version = mavlink_protocol_version;

  uint8_t pack(uint8_t* p) const {
    put_u32(p, custom_mode);
    p[4] = type;
    p[5] = autopilot;
    p[6] = base_mode;
    p[7] = system_status;
    p[8] = mavlink_version;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    custom_mode = r.u32(0);
    type = r.u8(4);
    autopilot = r.u8(5);
    base_mode = r.u8(6);
    system_status = r.u8(7);
    mavlink_version = r.u8(8);
  }

  bool armed() const { return (base_mode & mav_mode_flag_safety_armed) != 0; }
  // False unless base_mode says custom_mode is in use and it holds one of our modes.
  bool mode(Mode& out) const {
    if ((base_mode & mav_mode_flag_custom_mode_enabled) == 0 || custom_mode >= mode_count) return false;
    out = static_cast<Mode>(custom_mode);
    return true;
  }
};

// The vehicle's heartbeat: armed in every mode but disarmed; standby or active unless the caller
// reports something worse (MAV_STATE_CRITICAL, _EMERGENCY).
inline Heartbeat vehicle_heartbeat(Mode mode, uint8_t system_status) {
  Heartbeat h;
  h.custom_mode = static_cast<uint32_t>(mode);
  h.base_mode = static_cast<uint8_t>(mav_mode_flag_custom_mode_enabled |
                                     (mode == Mode::disarmed ? 0u : unsigned{mav_mode_flag_safety_armed}));
  h.system_status = system_status;
  return h;
}
inline Heartbeat vehicle_heartbeat(Mode mode) {
  return vehicle_heartbeat(mode, mode == Mode::disarmed ? mav_state_standby : mav_state_active);
}

// param_id: up to 16 characters, NUL-padded, no NUL when all 16 are used (see set_text,
// text_equals, copy_text in wire.hpp). param_index -1: look the parameter up by param_id.
struct ParamRequestRead : MessageInfo<20, 214, 20, 20> {
  int16_t param_index = -1;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  char param_id[16] = {};

  uint8_t pack(uint8_t* p) const {
    put_i16(p, param_index);
    p[2] = target_system;
    p[3] = target_component;
    put_text(p + 4, param_id);
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    param_index = r.i16(0);
    target_system = r.u8(2);
    target_component = r.u8(3);
    r.text(4, param_id);
  }
};

struct ParamRequestList : MessageInfo<21, 159, 2, 2> {
  uint8_t target_system = 0;
  uint8_t target_component = 0;

  uint8_t pack(uint8_t* p) const {
    p[0] = target_system;
    p[1] = target_component;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    target_system = r.u8(0);
    target_component = r.u8(1);
  }
};

struct ParamValue : MessageInfo<22, 220, 25, 25> {
  float param_value = 0.0f;
  uint16_t param_count = 0;
  uint16_t param_index = 0;
  char param_id[16] = {};
  uint8_t param_type = mav_param_type_real32;

  uint8_t pack(uint8_t* p) const {
    put_float(p, param_value);
    put_u16(p + 4, param_count);
    put_u16(p + 6, param_index);
    put_text(p + 8, param_id);
    p[24] = param_type;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    param_value = r.f32(0);
    param_count = r.u16(4);
    param_index = r.u16(6);
    r.text(8, param_id);
    param_type = r.u8(24);
  }
};

struct ParamSet : MessageInfo<23, 168, 23, 23> {
  float param_value = 0.0f;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  char param_id[16] = {};
  uint8_t param_type = mav_param_type_real32;

  uint8_t pack(uint8_t* p) const {
    put_float(p, param_value);
    p[4] = target_system;
    p[5] = target_component;
    put_text(p + 6, param_id);
    p[22] = param_type;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    param_value = r.f32(0);
    target_system = r.u8(4);
    target_component = r.u8(5);
    r.text(6, param_id);
    param_type = r.u8(22);
  }
};

// Pressures in hPa, temperatures in cdegC; temperature_press_diff is an extension (0: none).
struct ScaledPressure : MessageInfo<29, 115, 16, 14> {
  uint32_t time_boot_ms = 0;
  float press_abs = 0.0f;
  float press_diff = 0.0f;
  int16_t temperature = 0;
  int16_t temperature_press_diff = 0;

  uint8_t pack(uint8_t* p) const {
    put_u32(p, time_boot_ms);
    put_float(p + 4, press_abs);
    put_float(p + 8, press_diff);
    put_i16(p + 12, temperature);
    put_i16(p + 14, temperature_press_diff);
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    time_boot_ms = r.u32(0);
    press_abs = r.f32(4);
    press_diff = r.f32(8);
    temperature = r.i16(12);
    temperature_press_diff = r.i16(14);
  }
};

// rad and rad/s.
struct Attitude : MessageInfo<30, 39, 28, 28> {
  uint32_t time_boot_ms = 0;
  float roll = 0.0f;
  float pitch = 0.0f;
  float yaw = 0.0f;
  float rollspeed = 0.0f;
  float pitchspeed = 0.0f;
  float yawspeed = 0.0f;

  uint8_t pack(uint8_t* p) const {
    put_u32(p, time_boot_ms);
    put_float(p + 4, roll);
    put_float(p + 8, pitch);
    put_float(p + 12, yaw);
    put_float(p + 16, rollspeed);
    put_float(p + 20, pitchspeed);
    put_float(p + 24, yawspeed);
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    time_boot_ms = r.u32(0);
    roll = r.f32(4);
    pitch = r.f32(8);
    yaw = r.f32(12);
    rollspeed = r.f32(16);
    pitchspeed = r.f32(20);
    yawspeed = r.f32(24);
  }
};

// m and m/s, NED: z is the depth.
struct LocalPositionNed : MessageInfo<32, 185, 28, 28> {
  uint32_t time_boot_ms = 0;
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  float vx = 0.0f;
  float vy = 0.0f;
  float vz = 0.0f;

  uint8_t pack(uint8_t* p) const {
    put_u32(p, time_boot_ms);
    put_float(p + 4, x);
    put_float(p + 8, y);
    put_float(p + 12, z);
    put_float(p + 16, vx);
    put_float(p + 20, vy);
    put_float(p + 24, vz);
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    time_boot_ms = r.u32(0);
    x = r.f32(4);
    y = r.f32(8);
    z = r.f32(12);
    vx = r.f32(16);
    vy = r.f32(20);
    vz = r.f32(24);
  }
};

// servo_raw[i] is servoN_raw with N = i + 1, in us. The extensions servo9..16_raw are not
// modelled (three thrusters): they are not sent and are ignored on receipt.
struct ServoOutputRaw : MessageInfo<36, 222, 21, 21> {
  uint32_t time_usec = 0;
  uint16_t servo_raw[8] = {};
  uint8_t port = 0;

  uint8_t pack(uint8_t* p) const {
    put_u32(p, time_usec);
    for (uint8_t i = 0; i < 8; ++i) put_u16(p + 4 + 2 * i, servo_raw[i]);
    p[20] = port;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    time_usec = r.u32(0);
    for (uint8_t i = 0; i < 8; ++i) servo_raw[i] = r.u16(4u + 2u * i);
    port = r.u8(20);
  }
};

// Axes in [-1000, 1000] (z: ArduSub convention [0, 1000], 500 neutral), INT16_MAX = invalid.
// Extensions (buttons2, enabled_extensions, s, t, aux1..6) are not modelled.
struct ManualControl : MessageInfo<69, 243, 11, 11> {
  int16_t x = 0;
  int16_t y = 0;
  int16_t z = 0;
  int16_t r = 0;
  uint16_t buttons = 0;
  uint8_t target = 0;

  uint8_t pack(uint8_t* p) const {
    put_i16(p, x);
    put_i16(p + 2, y);
    put_i16(p + 4, z);
    put_i16(p + 6, r);
    put_u16(p + 8, buttons);
    p[10] = target;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader rd(payload, len);
    x = rd.i16(0);
    y = rd.i16(2);
    z = rd.i16(4);
    r = rd.i16(6);
    buttons = rd.u16(8);
    target = rd.u8(10);
  }
};

// param[i] is paramN with N = i + 1.
struct CommandLong : MessageInfo<76, 152, 33, 33> {
  float param[7] = {};
  uint16_t command = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t confirmation = 0;

  uint8_t pack(uint8_t* p) const {
    for (uint8_t i = 0; i < 7; ++i) put_float(p + 4 * i, param[i]);
    put_u16(p + 28, command);
    p[30] = target_system;
    p[31] = target_component;
    p[32] = confirmation;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    for (uint8_t i = 0; i < 7; ++i) param[i] = r.f32(4u * i);
    command = r.u16(28);
    target_system = r.u8(30);
    target_component = r.u8(31);
    confirmation = r.u8(32);
  }
};

// progress, result_param2 and the targets are extensions, all modelled.
struct CommandAck : MessageInfo<77, 143, 10, 3> {
  uint16_t command = 0;
  uint8_t result = 0;
  uint8_t progress = 0;
  int32_t result_param2 = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;

  uint8_t pack(uint8_t* p) const {
    put_u16(p, command);
    p[2] = result;
    p[3] = progress;
    put_i32(p + 4, result_param2);
    p[8] = target_system;
    p[9] = target_component;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    command = r.u16(0);
    result = r.u8(2);
    progress = r.u8(3);
    result_param2 = r.i32(4);
    target_system = r.u8(8);
    target_component = r.u8(9);
  }
};

// The station's depth (z, m, positive down) and heading (yaw, rad) setpoints; type_mask says
// which of the fields count (position_target_* bits set = ignored).
struct SetPositionTargetLocalNed : MessageInfo<84, 143, 53, 53> {
  uint32_t time_boot_ms = 0;
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  float vx = 0.0f;
  float vy = 0.0f;
  float vz = 0.0f;
  float afx = 0.0f;
  float afy = 0.0f;
  float afz = 0.0f;
  float yaw = 0.0f;
  float yaw_rate = 0.0f;
  uint16_t type_mask = position_target_depth_yaw_only;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t coordinate_frame = mav_frame_local_ned;

  bool uses_depth() const { return (type_mask & position_target_z_ignore) == 0; }
  bool uses_yaw() const { return (type_mask & position_target_yaw_ignore) == 0; }

  uint8_t pack(uint8_t* p) const {
    put_u32(p, time_boot_ms);
    put_float(p + 4, x);
    put_float(p + 8, y);
    put_float(p + 12, z);
    put_float(p + 16, vx);
    put_float(p + 20, vy);
    put_float(p + 24, vz);
    put_float(p + 28, afx);
    put_float(p + 32, afy);
    put_float(p + 36, afz);
    put_float(p + 40, yaw);
    put_float(p + 44, yaw_rate);
    put_u16(p + 48, type_mask);
    p[50] = target_system;
    p[51] = target_component;
    p[52] = coordinate_frame;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    time_boot_ms = r.u32(0);
    x = r.f32(4);
    y = r.f32(8);
    z = r.f32(12);
    vx = r.f32(16);
    vy = r.f32(20);
    vz = r.f32(24);
    afx = r.f32(28);
    afy = r.f32(32);
    afz = r.f32(36);
    yaw = r.f32(40);
    yaw_rate = r.f32(44);
    type_mask = r.u16(48);
    target_system = r.u8(50);
    target_component = r.u8(51);
    coordinate_frame = r.u8(52);
  }
};

inline SetPositionTargetLocalNed depth_yaw_target(float depth_m, float yaw_rad, uint8_t target_system,
                                                  uint8_t target_component, uint32_t time_boot_ms) {
  SetPositionTargetLocalNed t;
  t.time_boot_ms = time_boot_ms;
  t.z = depth_m;
  t.yaw = yaw_rad;
  t.target_system = target_system;
  t.target_component = target_component;
  return t;
}

// name: up to 10 characters, no NUL when all 10 are used.
struct NamedValueFloat : MessageInfo<251, 170, 18, 18> {
  uint32_t time_boot_ms = 0;
  float value = 0.0f;
  char name[10] = {};

  uint8_t pack(uint8_t* p) const {
    put_u32(p, time_boot_ms);
    put_float(p + 4, value);
    put_text(p + 8, name);
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    time_boot_ms = r.u32(0);
    value = r.f32(4);
    r.text(8, name);
  }
};

// text: up to 50 characters, no NUL when all 50 are used. text_id (common.xml's "id", renamed
// because id is the message id here) and chunk_seq are extensions that join longer texts
// (text_id 0: a single-chunk text).
struct Statustext : MessageInfo<253, 83, 54, 51> {
  uint8_t severity = mav_severity_info;
  char text[50] = {};
  uint16_t text_id = 0;
  uint8_t chunk_seq = 0;

  uint8_t pack(uint8_t* p) const {
    p[0] = severity;
    put_text(p + 1, text);
    put_u16(p + 51, text_id);
    p[53] = chunk_seq;
    return length;
  }
  void unpack(const uint8_t* payload, uint8_t len) {
    const PayloadReader r(payload, len);
    severity = r.u8(0);
    r.text(1, text);
    text_id = r.u16(51);
    chunk_seq = r.u8(53);
  }
};

// CRC_EXTRA of the messages above, -1 for any other id (the decoder cannot check those).
inline int16_t crc_extra_of(uint32_t msgid) {
  // All ids of the subset fit a byte, and an 8-bit switch is a third the size on the AVR; a
  // message with a larger id needs its own test before this one.
  static_assert(Statustext::id <= 0xFFu && NamedValueFloat::id <= 0xFFu, "8-bit switch");
  if (msgid > 0xFFu) return -1;
  switch (static_cast<uint8_t>(msgid)) {
    case Heartbeat::id: return Heartbeat::crc_extra;
    case ParamRequestRead::id: return ParamRequestRead::crc_extra;
    case ParamRequestList::id: return ParamRequestList::crc_extra;
    case ParamValue::id: return ParamValue::crc_extra;
    case ParamSet::id: return ParamSet::crc_extra;
    case ScaledPressure::id: return ScaledPressure::crc_extra;
    case Attitude::id: return Attitude::crc_extra;
    case LocalPositionNed::id: return LocalPositionNed::crc_extra;
    case ServoOutputRaw::id: return ServoOutputRaw::crc_extra;
    case ManualControl::id: return ManualControl::crc_extra;
    case CommandLong::id: return CommandLong::crc_extra;
    case CommandAck::id: return CommandAck::crc_extra;
    case SetPositionTargetLocalNed::id: return SetPositionTargetLocalNed::crc_extra;
    case NamedValueFloat::id: return NamedValueFloat::crc_extra;
    case Statustext::id: return Statustext::crc_extra;
    default: return -1;
  }
}

}  // namespace link
}  // namespace microrov

#endif
