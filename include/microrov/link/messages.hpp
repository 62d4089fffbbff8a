// The subset of MAVLink common.xml messages the vehicle and the station exchange, written by hand
// from the definitions (see docs/link.md for the table and where the constants were checked).
// Freestanding C++14.
//
// Each message is declared once, as the list of its fields in wire order — base fields sorted by
// type size, largest first, extensions last — with their types and default values (see "how a
// message is declared"). Each struct carries id, crc_extra, length (bytes pack() writes: base
// fields plus the extension fields modelled here) and base_length (without extensions).
// pack(payload) writes the fields and returns length; unpack(payload, len) reads them back,
// zero-extending short payloads and ignoring extension bytes not modelled. Frame with
// encode()/Sender and decode() from frame.hpp.
#ifndef MICROROV_LINK_MESSAGES_HPP
#define MICROROV_LINK_MESSAGES_HPP

#include <stddef.h>
#include <stdint.h>

#include "microrov/link/frame.hpp"
#include "microrov/link/wire.hpp"

namespace microrov {
namespace link {

// Id and CRC_EXTRA, and common.xml's base and full payload lengths, as published; Length and
// BaseLength as the field list adds them up (MICROROV_LINK_LENGTHS), checked against them.
// max_length is common.xml's full length: the longest payload a sender of this dialect puts on
// the wire, extensions not modelled here included (the decoder refuses a longer claim).
template <uint32_t Id, uint8_t CrcExtra, uint8_t XmlBaseLength, uint8_t XmlLength, unsigned Length, unsigned BaseLength>
struct MessageInfo {
  static_assert(BaseLength == XmlBaseLength, "the base fields add up to common.xml's base length");
  static_assert(BaseLength <= Length && Length <= XmlLength, "the extensions modelled are common.xml's, or fewer");
  static constexpr uint32_t id = Id;
  static constexpr uint8_t crc_extra = CrcExtra;
  static constexpr uint8_t length = static_cast<uint8_t>(Length);
  static constexpr uint8_t base_length = static_cast<uint8_t>(BaseLength);
  static constexpr uint8_t max_length = XmlLength;
};
#if __cplusplus < 201703L
// C++14 needs namespace-scope definitions once a constant is bound to a reference.
template <uint32_t I, uint8_t C, uint8_t XB, uint8_t XL, unsigned L, unsigned B>
constexpr uint32_t MessageInfo<I, C, XB, XL, L, B>::id;
template <uint32_t I, uint8_t C, uint8_t XB, uint8_t XL, unsigned L, unsigned B>
constexpr uint8_t MessageInfo<I, C, XB, XL, L, B>::crc_extra;
template <uint32_t I, uint8_t C, uint8_t XB, uint8_t XL, unsigned L, unsigned B>
constexpr uint8_t MessageInfo<I, C, XB, XL, L, B>::length;
template <uint32_t I, uint8_t C, uint8_t XB, uint8_t XL, unsigned L, unsigned B>
constexpr uint8_t MessageInfo<I, C, XB, XL, L, B>::base_length;
template <uint32_t I, uint8_t C, uint8_t XB, uint8_t XL, unsigned L, unsigned B>
constexpr uint8_t MessageInfo<I, C, XB, XL, L, B>::max_length;
#endif

// What a receiver checks a frame of one id against: its CRC_EXTRA and the longest payload its
// message has on the wire. max_length 0 marks an id not known (a MAVLink 2 payload keeps at least
// one byte, so no message has 0).
struct MessageCheck {
  uint8_t crc_extra;
  uint8_t max_length;
  bool known() const { return max_length != 0; }
};
template <typename Msg>
constexpr MessageCheck check_of() {
  return MessageCheck{Msg::crc_extra, Msg::max_length};
}

// ---- how a message is declared ----
// Once: an X-macro lists its fields in wire order, and the struct expands the list.
//
//   #define MICROROV_LINK_EXAMPLE(BASE, EXT)      one entry a line, each ending in a backslash:
//     BASE(uint32_t, time_boot_ms, 0)               base fields: type size largest first (arrays
//     BASE(char[10], name, {})                      by their element type), equal sizes in XML order
//     EXT(uint16_t, extra, 0)                       extensions modelled, in XML order
//   struct Example : MessageInfo<id, crc_extra, base length, length (both common.xml's),
//                                MICROROV_LINK_LENGTHS(MICROROV_LINK_EXAMPLE)> {
//     MICROROV_LINK_MESSAGE(MICROROV_LINK_EXAMPLE)
//     (helpers)
//   };
//
// An entry is a type that has a WireField (wire.hpp: uint8_t, int16_t, uint16_t, int32_t,
// uint32_t, float, an array of one, char[N] for texts), the member's name and its default value.
// MICROROV_LINK_LENGTHS adds up the sizes for length and base_length. MICROROV_LINK_MESSAGE
// declares the members; a Layout struct of one uint8_t[size] per field, so that
// offsetof(Msg::Layout, field) is the field's offset in the payload; pack() and unpack(), which
// put and get each field at its offset; and for_each_field(visit), which calls
// visit(type, name, offset, extension) per field (type and name as written in the list). The
// compiler checks that the base fields are in wire order and add up to common.xml's base length,
// and that the extensions do not pass its full length.
template <typename T>
using field_t = T;  // so that an array type can be written as one macro argument: char[16]

constexpr bool largest_first(unsigned) { return true; }
template <typename... Rest>
constexpr bool largest_first(unsigned a, unsigned b, Rest... rest) {
  return a >= b && largest_first(b, rest...);
}

#define MICROROV_LINK_SKIP(type, name, init)
#define MICROROV_LINK_SIZE(type, name, init) +::microrov::link::WireField<type>::size
#define MICROROV_LINK_ELEMENT_SIZE(type, name, init) , ::microrov::link::WireField<type>::element_size
#define MICROROV_LINK_MEMBER(type, name, init) ::microrov::link::field_t<type> name = init;
#define MICROROV_LINK_LAYOUT(type, name, init) uint8_t name[::microrov::link::WireField<type>::size];
#define MICROROV_LINK_PUT(type, name, init) ::microrov::link::WireField<type>::put(out_ + offsetof(Layout, name), name);
#define MICROROV_LINK_GET(type, name, init) \
  ::microrov::link::WireField<type>::get(in_, static_cast<unsigned>(offsetof(Layout, name)), name);
#define MICROROV_LINK_VISIT(type, name, extension) \
  visit(#type, #name, static_cast<uint8_t>(offsetof(Layout, name)), extension);
#define MICROROV_LINK_VISIT_BASE(type, name, init) MICROROV_LINK_VISIT(type, name, false)
#define MICROROV_LINK_VISIT_EXTENSION(type, name, init) MICROROV_LINK_VISIT(type, name, true)

// Length and BaseLength of MessageInfo.
#define MICROROV_LINK_LENGTHS(FIELDS) \
  (0 FIELDS(MICROROV_LINK_SIZE, MICROROV_LINK_SIZE)), (0 FIELDS(MICROROV_LINK_SIZE, MICROROV_LINK_SKIP))

#define MICROROV_LINK_MESSAGE(FIELDS)                                                                     \
  FIELDS(MICROROV_LINK_MEMBER, MICROROV_LINK_MEMBER)                                                      \
  struct Layout {                                                                                         \
    FIELDS(MICROROV_LINK_LAYOUT, MICROROV_LINK_LAYOUT)                                                    \
  };                                                                                                      \
  static_assert(::microrov::link::largest_first(255 FIELDS(MICROROV_LINK_ELEMENT_SIZE, MICROROV_LINK_SKIP)), \
                "the base fields in wire order: by type size, largest first");                            \
  uint8_t pack(uint8_t* out_) const {                                                                     \
    FIELDS(MICROROV_LINK_PUT, MICROROV_LINK_PUT)                                                          \
    return length;                                                                                        \
  }                                                                                                       \
  void unpack(const uint8_t* payload_, uint8_t len_) {                                                    \
    const ::microrov::link::PayloadReader in_(payload_, len_);                                            \
    FIELDS(MICROROV_LINK_GET, MICROROV_LINK_GET)                                                          \
  }                                                                                                       \
  template <typename Visitor>                                                                             \
  static void for_each_field(Visitor&& visit) {                                                          \
    FIELDS(MICROROV_LINK_VISIT_BASE, MICROROV_LINK_VISIT_EXTENSION)                                       \
  }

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

#define MICROROV_LINK_HEARTBEAT(BASE, EXT)         \
  BASE(uint32_t, custom_mode, 0)                   \
  BASE(uint8_t, type, mav_type_submarine)          \
  BASE(uint8_t, autopilot, mav_autopilot_generic)  \
  BASE(uint8_t, base_mode, 0)                      \
  BASE(uint8_t, system_status, mav_state_standby)  \
  BASE(uint8_t, mavlink_version, mavlink_protocol_version)
struct Heartbeat : MessageInfo<0, 50, 9, 9, MICROROV_LINK_LENGTHS(MICROROV_LINK_HEARTBEAT)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_HEARTBEAT)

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
#define MICROROV_LINK_PARAM_REQUEST_READ(BASE, EXT) \
  BASE(int16_t, param_index, -1)                    \
  BASE(uint8_t, target_system, 0)                   \
  BASE(uint8_t, target_component, 0)                \
  BASE(char[16], param_id, {})
struct ParamRequestRead : MessageInfo<20, 214, 20, 20, MICROROV_LINK_LENGTHS(MICROROV_LINK_PARAM_REQUEST_READ)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_PARAM_REQUEST_READ)
};

#define MICROROV_LINK_PARAM_REQUEST_LIST(BASE, EXT) \
  BASE(uint8_t, target_system, 0)                   \
  BASE(uint8_t, target_component, 0)
struct ParamRequestList : MessageInfo<21, 159, 2, 2, MICROROV_LINK_LENGTHS(MICROROV_LINK_PARAM_REQUEST_LIST)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_PARAM_REQUEST_LIST)
};

#define MICROROV_LINK_PARAM_VALUE(BASE, EXT) \
  BASE(float, param_value, 0.0f)             \
  BASE(uint16_t, param_count, 0)             \
  BASE(uint16_t, param_index, 0)             \
  BASE(char[16], param_id, {})               \
  BASE(uint8_t, param_type, mav_param_type_real32)
struct ParamValue : MessageInfo<22, 220, 25, 25, MICROROV_LINK_LENGTHS(MICROROV_LINK_PARAM_VALUE)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_PARAM_VALUE)
};

#define MICROROV_LINK_PARAM_SET(BASE, EXT) \
  BASE(float, param_value, 0.0f)           \
  BASE(uint8_t, target_system, 0)          \
  BASE(uint8_t, target_component, 0)       \
  BASE(char[16], param_id, {})             \
  BASE(uint8_t, param_type, mav_param_type_real32)
struct ParamSet : MessageInfo<23, 168, 23, 23, MICROROV_LINK_LENGTHS(MICROROV_LINK_PARAM_SET)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_PARAM_SET)
};

// Pressures in hPa, temperatures in cdegC; temperature_press_diff is an extension (0: none).
#define MICROROV_LINK_SCALED_PRESSURE(BASE, EXT) \
  BASE(uint32_t, time_boot_ms, 0)                \
  BASE(float, press_abs, 0.0f)                   \
  BASE(float, press_diff, 0.0f)                  \
  BASE(int16_t, temperature, 0)                  \
  EXT(int16_t, temperature_press_diff, 0)
struct ScaledPressure : MessageInfo<29, 115, 14, 16, MICROROV_LINK_LENGTHS(MICROROV_LINK_SCALED_PRESSURE)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_SCALED_PRESSURE)
};

// rad and rad/s.
#define MICROROV_LINK_ATTITUDE(BASE, EXT) \
  BASE(uint32_t, time_boot_ms, 0)         \
  BASE(float, roll, 0.0f)                 \
  BASE(float, pitch, 0.0f)                \
  BASE(float, yaw, 0.0f)                  \
  BASE(float, rollspeed, 0.0f)            \
  BASE(float, pitchspeed, 0.0f)           \
  BASE(float, yawspeed, 0.0f)
struct Attitude : MessageInfo<30, 39, 28, 28, MICROROV_LINK_LENGTHS(MICROROV_LINK_ATTITUDE)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_ATTITUDE)
};

// m and m/s, NED: z is the depth.
#define MICROROV_LINK_LOCAL_POSITION_NED(BASE, EXT) \
  BASE(uint32_t, time_boot_ms, 0)                   \
  BASE(float, x, 0.0f)                              \
  BASE(float, y, 0.0f)                              \
  BASE(float, z, 0.0f)                              \
  BASE(float, vx, 0.0f)                             \
  BASE(float, vy, 0.0f)                             \
  BASE(float, vz, 0.0f)
struct LocalPositionNed : MessageInfo<32, 185, 28, 28, MICROROV_LINK_LENGTHS(MICROROV_LINK_LOCAL_POSITION_NED)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_LOCAL_POSITION_NED)
};

// servo_raw[i] is servoN_raw with N = i + 1, in us. The extensions servo9..16_raw are not
// modelled (three thrusters): they are not sent and are ignored on receipt.
#define MICROROV_LINK_SERVO_OUTPUT_RAW(BASE, EXT) \
  BASE(uint32_t, time_usec, 0)                    \
  BASE(uint16_t[8], servo_raw, {})                \
  BASE(uint8_t, port, 0)
struct ServoOutputRaw : MessageInfo<36, 222, 21, 37, MICROROV_LINK_LENGTHS(MICROROV_LINK_SERVO_OUTPUT_RAW)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_SERVO_OUTPUT_RAW)
};

// Axes in [-1000, 1000] (z: ArduSub convention [0, 1000], 500 neutral), INT16_MAX = invalid.
// Extensions (buttons2, enabled_extensions, s, t, aux1..6) are not modelled.
#define MICROROV_LINK_MANUAL_CONTROL(BASE, EXT) \
  BASE(int16_t, x, 0)                           \
  BASE(int16_t, y, 0)                           \
  BASE(int16_t, z, 0)                           \
  BASE(int16_t, r, 0)                           \
  BASE(uint16_t, buttons, 0)                    \
  BASE(uint8_t, target, 0)
struct ManualControl : MessageInfo<69, 243, 11, 30, MICROROV_LINK_LENGTHS(MICROROV_LINK_MANUAL_CONTROL)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_MANUAL_CONTROL)
};

// param[i] is paramN with N = i + 1.
#define MICROROV_LINK_COMMAND_LONG(BASE, EXT) \
  BASE(float[7], param, {})                   \
  BASE(uint16_t, command, 0)                  \
  BASE(uint8_t, target_system, 0)             \
  BASE(uint8_t, target_component, 0)          \
  BASE(uint8_t, confirmation, 0)
struct CommandLong : MessageInfo<76, 152, 33, 33, MICROROV_LINK_LENGTHS(MICROROV_LINK_COMMAND_LONG)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_COMMAND_LONG)
};

// progress, result_param2 and the targets are extensions, all modelled.
#define MICROROV_LINK_COMMAND_ACK(BASE, EXT) \
  BASE(uint16_t, command, 0)                 \
  BASE(uint8_t, result, 0)                   \
  EXT(uint8_t, progress, 0)                  \
  EXT(int32_t, result_param2, 0)             \
  EXT(uint8_t, target_system, 0)             \
  EXT(uint8_t, target_component, 0)
struct CommandAck : MessageInfo<77, 143, 3, 10, MICROROV_LINK_LENGTHS(MICROROV_LINK_COMMAND_ACK)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_COMMAND_ACK)
};

// The station's depth (z, m, positive down) and heading (yaw, rad) setpoints; type_mask says
// which of the fields count (position_target_* bits set = ignored).
#define MICROROV_LINK_SET_POSITION_TARGET_LOCAL_NED(BASE, EXT) \
  BASE(uint32_t, time_boot_ms, 0)                              \
  BASE(float, x, 0.0f)                                         \
  BASE(float, y, 0.0f)                                         \
  BASE(float, z, 0.0f)                                         \
  BASE(float, vx, 0.0f)                                        \
  BASE(float, vy, 0.0f)                                        \
  BASE(float, vz, 0.0f)                                        \
  BASE(float, afx, 0.0f)                                       \
  BASE(float, afy, 0.0f)                                       \
  BASE(float, afz, 0.0f)                                       \
  BASE(float, yaw, 0.0f)                                       \
  BASE(float, yaw_rate, 0.0f)                                  \
  BASE(uint16_t, type_mask, position_target_depth_yaw_only)    \
  BASE(uint8_t, target_system, 0)                              \
  BASE(uint8_t, target_component, 0)                           \
  BASE(uint8_t, coordinate_frame, mav_frame_local_ned)
struct SetPositionTargetLocalNed
    : MessageInfo<84, 143, 53, 53, MICROROV_LINK_LENGTHS(MICROROV_LINK_SET_POSITION_TARGET_LOCAL_NED)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_SET_POSITION_TARGET_LOCAL_NED)

  bool uses_depth() const { return (type_mask & position_target_z_ignore) == 0; }
  bool uses_yaw() const { return (type_mask & position_target_yaw_ignore) == 0; }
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
#define MICROROV_LINK_NAMED_VALUE_FLOAT(BASE, EXT) \
  BASE(uint32_t, time_boot_ms, 0)                  \
  BASE(float, value, 0.0f)                         \
  BASE(char[10], name, {})
struct NamedValueFloat : MessageInfo<251, 170, 18, 18, MICROROV_LINK_LENGTHS(MICROROV_LINK_NAMED_VALUE_FLOAT)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_NAMED_VALUE_FLOAT)
};

// text: up to 50 characters, no NUL when all 50 are used. text_id (common.xml's "id", renamed
// because id is the message id here) and chunk_seq are extensions that join longer texts
// (text_id 0: a single-chunk text).
#define MICROROV_LINK_STATUSTEXT(BASE, EXT) \
  BASE(uint8_t, severity, mav_severity_info) \
  BASE(char[50], text, {})                   \
  EXT(uint16_t, text_id, 0)                  \
  EXT(uint8_t, chunk_seq, 0)
struct Statustext : MessageInfo<253, 83, 51, 54, MICROROV_LINK_LENGTHS(MICROROV_LINK_STATUSTEXT)> {
  MICROROV_LINK_MESSAGE(MICROROV_LINK_STATUSTEXT)
};

// The checks of the messages above; not known() for any other id (the decoder cannot check those).
inline MessageCheck message_check_of(uint32_t msgid) {
  // All ids of the subset fit a byte, and an 8-bit switch is a third the size on the AVR; a
  // message with a larger id needs its own test before this one.
  static_assert(Statustext::id <= 0xFFu && NamedValueFloat::id <= 0xFFu, "8-bit switch");
  if (msgid > 0xFFu) return MessageCheck{0, 0};
  switch (static_cast<uint8_t>(msgid)) {
    case Heartbeat::id: return check_of<Heartbeat>();
    case ParamRequestRead::id: return check_of<ParamRequestRead>();
    case ParamRequestList::id: return check_of<ParamRequestList>();
    case ParamValue::id: return check_of<ParamValue>();
    case ParamSet::id: return check_of<ParamSet>();
    case ScaledPressure::id: return check_of<ScaledPressure>();
    case Attitude::id: return check_of<Attitude>();
    case LocalPositionNed::id: return check_of<LocalPositionNed>();
    case ServoOutputRaw::id: return check_of<ServoOutputRaw>();
    case ManualControl::id: return check_of<ManualControl>();
    case CommandLong::id: return check_of<CommandLong>();
    case CommandAck::id: return check_of<CommandAck>();
    case SetPositionTargetLocalNed::id: return check_of<SetPositionTargetLocalNed>();
    case NamedValueFloat::id: return check_of<NamedValueFloat>();
    case Statustext::id: return check_of<Statustext>();
    default: return MessageCheck{0, 0};
  }
}

// CRC_EXTRA of the messages above, -1 for any other id.
inline int16_t crc_extra_of(uint32_t msgid) {
  const MessageCheck c = message_check_of(msgid);
  return c.known() ? c.crc_extra : -1;
}

}  // namespace link
}  // namespace microrov

// The field lists are this header's own; the macros that expand them stay, for other messages.
#undef MICROROV_LINK_HEARTBEAT
#undef MICROROV_LINK_PARAM_REQUEST_READ
#undef MICROROV_LINK_PARAM_REQUEST_LIST
#undef MICROROV_LINK_PARAM_VALUE
#undef MICROROV_LINK_PARAM_SET
#undef MICROROV_LINK_SCALED_PRESSURE
#undef MICROROV_LINK_ATTITUDE
#undef MICROROV_LINK_LOCAL_POSITION_NED
#undef MICROROV_LINK_SERVO_OUTPUT_RAW
#undef MICROROV_LINK_MANUAL_CONTROL
#undef MICROROV_LINK_COMMAND_LONG
#undef MICROROV_LINK_COMMAND_ACK
#undef MICROROV_LINK_SET_POSITION_TARGET_LOCAL_NED
#undef MICROROV_LINK_NAMED_VALUE_FLOAT
#undef MICROROV_LINK_STATUSTEXT

#endif
