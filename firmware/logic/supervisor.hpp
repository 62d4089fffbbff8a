// Modes, arming and the failsafes, apart from any hardware:
//   link:        armed and no ground-station HEARTBEAT for LINK_TMO_MS -> disarmed (thrusters
//                neutral at the next control tick); arming needs a fresh heartbeat, so after a
//                loss the vehicle stays disarmed until the link is back *and* an arm command comes.
//   depth limit: deeper than DEPTH_MAX_M -> the vertical thruster pushes up (ASCEND_CMD) until
//                0.1 m above the limit; the other loop keeps running as before.
//   sensors:     a depth (or gyro) fault while armed -> manual mode, sticks neutral; modes that
//                need the faulty sensor are refused until it recovers.
#ifndef MICROROV_FW_SUPERVISOR_HPP
#define MICROROV_FW_SUPERVISOR_HPP

#include <stdint.h>

#include "microrov/control/float_ops.hpp"
#include "microrov/link/messages.hpp"

namespace microrov {
namespace fw {

using link::Mode;

inline bool uses_depth(Mode m) { return m == Mode::depth_hold || m == Mode::depth_heading_hold; }
inline bool uses_heading(Mode m) { return m == Mode::heading_hold || m == Mode::depth_heading_hold; }

// Consecutive bad samples make a fault; a run of good ones clears it, unless the sensor is dead
// (PROM CRC bad, absent at boot).
class SensorHealth {
 public:
  static constexpr uint8_t fault_after = 3;
  static constexpr uint8_t recover_after = 50;

  void sample(bool ok) {
    if (ok) {
      bad_ = 0;
      // The first good sample makes a fresh sensor healthy; after a fault it takes a run.
      if (!healthy_ && !dead_ && (!seen_ || ++good_ >= recover_after)) healthy_ = true;
      seen_ = true;
    } else {
      good_ = 0;
      if (bad_ < 255) ++bad_;
      if (bad_ >= fault_after) healthy_ = false;
    }
  }
  void kill() {
    dead_ = true;
    healthy_ = false;
  }
  bool fault() const { return !healthy_; }  // also before the first sample: nothing to trust yet

 private:
  // All zero at start (no start-up code for a static instance).
  uint8_t bad_ = 0;
  uint8_t good_ = 0;
  bool healthy_ = false;
  bool seen_ = false;
  bool dead_ = false;
};

// Events of one tick, for STATUSTEXT and for the vehicle to zero its manual inputs.
enum Event : uint8_t {
  ev_link_lost = 1 << 0,
  ev_depth_limit = 1 << 1,
  ev_depth_fault = 1 << 2,
  ev_gyro_fault = 1 << 3,
  ev_to_manual = 1 << 4,  // the supervisor dropped the vehicle to manual: sticks to neutral
};

class Supervisor {
 public:
  static constexpr float depth_limit_hysteresis_m = 0.1f;

  void heartbeat(uint32_t now_ms) {
    last_hb_ms_ = now_ms;
    seen_hb_ = true;
  }
  bool link_ok(uint32_t now_ms, uint16_t timeout_ms) const {
    return seen_hb_ && static_cast<uint32_t>(now_ms - last_hb_ms_) < timeout_ms;
  }

  // COMMAND_LONG results (MAV_RESULT).
  uint8_t arm(bool on, bool link_up) {
    if (!on) {
      mode_ = Mode::disarmed;
      return link::mav_result_accepted;
    }
    if (!link_up) return link::mav_result_denied;
    if (mode_ == Mode::disarmed) {
      mode_ = Mode::manual;
      link_lost_ = false;
    }
    return link::mav_result_accepted;
  }
  uint8_t set_mode(Mode m, bool depth_ok, bool gyro_ok) {
    if (static_cast<uint8_t>(m) >= link::mode_count) return link::mav_result_denied;
    if (m == Mode::disarmed) return arm(false, false);
    if (mode_ == Mode::disarmed) return link::mav_result_denied;  // arm first
    if ((uses_depth(m) && !depth_ok) || (uses_heading(m) && !gyro_ok)) return link::mav_result_temporarily_rejected;
    mode_ = m;
    return link::mav_result_accepted;
  }

  // Once per control tick, before the controller; returns the events raised.
  uint8_t tick(bool link_up, bool depth_fault, bool gyro_fault, float depth, float max_depth) {
    uint8_t ev = 0;
    const bool armed = mode_ != Mode::disarmed;
    if (armed && !link_up) {
      mode_ = Mode::disarmed;
      link_lost_ = true;
      ev |= ev_link_lost;
    }
    if (depth_fault && depth_was_ok_) {
      ev |= ev_depth_fault;
      if (mode_ != Mode::disarmed) {
        mode_ = Mode::manual;
        ev |= ev_to_manual;
      }
    }
    if (gyro_fault && gyro_was_ok_) {
      ev |= ev_gyro_fault;
      if (uses_heading(mode_)) {
        mode_ = Mode::manual;
        ev |= ev_to_manual;
      }
    }
    depth_was_ok_ = !depth_fault;
    gyro_was_ok_ = !gyro_fault;
    if (mode_ == Mode::disarmed || depth_fault) {
      ascending_ = false;
    } else if (!ascending_ && control::greater_than_nonnegative(depth, max_depth)) {  // DEPTH_MAX_M >= 0.2
      ascending_ = true;
      ev |= ev_depth_limit;
    } else if (ascending_ && depth < max_depth - depth_limit_hysteresis_m) {
      ascending_ = false;
    }
    return ev;
  }

  void to_manual() {
    if (mode_ != Mode::disarmed) mode_ = Mode::manual;
  }

  Mode mode() const { return mode_; }
  bool armed() const { return mode_ != Mode::disarmed; }
  bool ascending() const { return ascending_; }
  bool link_lost() const { return link_lost_; }  // a link failsafe since the last arming

 private:
  uint32_t last_hb_ms_ = 0;
  Mode mode_ = Mode::disarmed;
  bool seen_hb_ = false;
  bool link_lost_ = false;
  bool ascending_ = false;
  bool depth_was_ok_ = false;  // a sensor that never worked raises no event, only refusals
  bool gyro_was_ok_ = false;
};

}  // namespace fw
}  // namespace microrov

#endif
