// Which telemetry message goes out at which control tick. The streams fall due at their rates
// and wait in a pending mask; each tick sends at most `per_tick` of them, highest priority first,
// so a burst never holds the loop up on a full UART buffer and a slow loop rate degrades the
// telemetry rate instead of the control.
#ifndef MICROROV_FW_TELEMETRY_HPP
#define MICROROV_FW_TELEMETRY_HPP

#include <stdint.h>

#include "flash.hpp"

namespace microrov {
namespace fw {

enum Stream : uint8_t {  // bit order = priority
  s_status = 1 << 0,     // STATUSTEXT from the queue
  s_heartbeat = 1 << 1,  // 1 Hz
  s_attitude = 1 << 2,   // TLM_HZ: heading, yaw rate
  s_position = 1 << 3,   // TLM_HZ: depth (LOCAL_POSITION_NED.z)
  s_flags = 1 << 4,      // 1 Hz: NAMED_VALUE_FLOAT "flags"
  s_reset = 1 << 5,      // once: NAMED_VALUE_FLOAT "reset" (MCUSR bits)
  s_ctrl = 1 << 6,       // TLM_HZ: SERVO_OUTPUT_RAW; NAMED_VALUE_FLOAT u_heave, u_yaw, depth_sp, yaw_sp
  // The PARAM_VALUEs of a PARAM_REQUEST_LIST, last: they fill the slots the streams leave (up
  // to three a tick), so a list never delays ATTITUDE or LOCAL_POSITION_NED (sent first, a
  // list of 31 held the position back for 0.2 s, a gap in the station's log).
  s_param = 1 << 7,
};

class TelemetryScheduler {
 public:
  static constexpr uint8_t per_tick = 3;

  // All zero until configure() (no start-up code for a static instance).
  // The 1 Hz streams are put half a fast period off the fast ones, so that a heartbeat never
  // pushes ATTITUDE or LOCAL_POSITION_NED to a later tick: the station's log keeps a uniform
  // time step.
  void configure(uint8_t loop_hz, uint8_t tlm_hz) {
    loop_hz_ = loop_hz;
    div_ = static_cast<uint8_t>(tlm_hz >= loop_hz ? 1 : loop_hz / tlm_hz);
    slow_ = static_cast<uint8_t>(div_ / 2);
  }

  // Marks the streams due at this tick. The controller's frames (about 180 bytes) go half a
  // fast period after ATTITUDE and LOCAL_POSITION_NED, so that no tick's burst is much over the
  // 128-byte transmit ring: a full ring makes the main loop wait, and meanwhile the receive ring
  // must hold what the station sends.
  void tick() {
    if (++fast_ >= div_) {
      fast_ = 0;
      pending_ |= s_attitude | s_position;
    }
    if (fast_ == div_ / 2) pending_ |= s_ctrl;
    if (++slow_ >= loop_hz_) {
      slow_ = 0;
      pending_ |= s_heartbeat | s_flags;
    }
  }
  void request(uint8_t streams) { pending_ |= streams; }

  // The next stream to send this tick (clearing it), or 0 when done for this tick.
  uint8_t next(uint8_t& sent_this_tick) {
    if (sent_this_tick >= per_tick || pending_ == 0) return 0;
    const uint8_t s = static_cast<uint8_t>(pending_ & static_cast<uint8_t>(-pending_));  // lowest bit
    pending_ = static_cast<uint8_t>(pending_ & ~s);
    ++sent_this_tick;
    return s;
  }
  uint8_t pending() const { return pending_; }

 private:
  uint8_t loop_hz_ = 0;
  uint8_t div_ = 0;
  uint8_t fast_ = 0;
  uint8_t slow_ = 0;
  uint8_t pending_ = 0;
};

// NAMED_VALUE_FLOAT names, NUL-separated, in Named order.
enum Named : uint8_t { nv_flags, nv_reset, nv_u_heave, nv_u_yaw, nv_depth_sp, nv_yaw_sp, nv_turb };
static const char named_names[] FW_FLASH = "flags\0reset\0u_heave\0u_yaw\0depth_sp\0yaw_sp\0turb";

// STATUSTEXT messages, kept in flash; the queue holds their numbers.
enum Text : uint8_t {
  t_reset_power,
  t_reset_external,
  t_reset_brownout,
  t_reset_watchdog,
  t_params_defaults,
  t_link_lost,
  t_depth_limit,
  t_depth_fault,
  t_gyro_fault,
  t_prom_crc,
  t_exp_done,
  t_depth_sp_refused,
  t_yaw_sp_refused,
  t_setpoint_frame,
  t_sticks_refused,
  text_count
};

// Severity (MAV_SEVERITY) as the first character, each text NUL-terminated, in Text order.
static const char text_table[] FW_FLASH =
    "\x06reset: power-on\0"
    "\x05reset: external\0"
    "\x04reset: brown-out\0"
    "\x02reset: watchdog\0"
    "\x03params bad: defaults\0"
    "\x02" "link lost: disarmed\0"
    "\x02" "max depth: ascending\0"
    "\x02" "depth sensor: manual\0"
    "\x02" "gyro fault: manual\0"
    "\x03" "depth PROM CRC bad\0"
    "\x06" "experiment done\0"
    "\x04" "depth setpoint refused: range\0"
    "\x04" "yaw setpoint refused: range\0"
    "\x04" "setpoint refused: frame\0"
    "\x04" "sticks refused: range";

// Copies text t into out (NUL-padded) and returns its severity.
template <unsigned N>
inline uint8_t text_of(Text t, char (&out)[N]) {
  const char* p = flash_nth(text_table, t);
  const uint8_t severity = flash_byte(p++);
  unsigned i = 0;
  for (char c; i < N && (c = static_cast<char>(flash_byte(p + i))) != 0; ++i) out[i] = c;
  for (; i < N; ++i) out[i] = 0;
  return severity;
}

// Pending texts as one bit each: a text raised twice before it is sent goes out once, and they
// leave in Text order.
static_assert(text_count <= 16, "one bit per text in TextQueue");
class TextQueue {
 public:
  void push(Text t) { pending_ = static_cast<uint16_t>(pending_ | (1u << t)); }
  bool pop(Text& t) {
    for (uint8_t i = 0; i < text_count; ++i)
      if (pending_ & (1u << i)) {
        pending_ = static_cast<uint16_t>(pending_ & ~(1u << i));
        t = static_cast<Text>(i);
        return true;
      }
    return false;
  }
  bool empty() const { return pending_ == 0; }

 private:
  uint16_t pending_ = 0;
};

}  // namespace fw
}  // namespace microrov

#endif
