// The vehicle's logic: MAVLink commands in, the control step, telemetry out. No hardware here:
// the HAL feeds sensor samples and received frames, calls step() from the control tick, writes
// the returned thruster commands, and passes a function that sends bytes on the UART. The
// GoogleTest suite drives this same class with fake time and sensors.
#ifndef MICROROV_FW_VEHICLE_HPP
#define MICROROV_FW_VEHICLE_HPP

#include <stddef.h>
#include <stdint.h>

#ifdef __AVR__
inline void* operator new(size_t, void* p) noexcept { return p; }  // no <new> in avr-libc
#else
#include <new>
#endif

#include "experiment.hpp"
#include "heading.hpp"
#include "microrov/control/mimo_controller.hpp"
#include "microrov/link/frame.hpp"
#include "microrov/link/messages.hpp"
#include "microrov/link/vehicle_flags.hpp"
#include "ms5837.hpp"
#include "params.hpp"
#include "supervisor.hpp"
#include "telemetry.hpp"

namespace microrov {
namespace fw {

using Thrust = control::ThrusterCommands<float>;
// The loops without the derivative and back-calculation the firmware never uses (flash).
using Controller = control::MimoController<float, control::PiLean>;

// NAMED_VALUE_FLOAT "flags": link/vehicle_flags.hpp.

// The turbidity sensor's ADC: 16 readings make one oversampled value; a reading within a count
// of either rail marks the window (a stuck, shorted or saturated sensor).
constexpr uint8_t turb_window = 16;
constexpr uint16_t turb_rail_low = 1, turb_rail_high = 1022;

// Reset causes as MCUSR holds them (PORF, EXTRF, BORF, WDRF).
enum ResetCause : uint8_t { reset_power = 1, reset_external = 2, reset_brownout = 4, reset_watchdog = 8 };

constexpr uint8_t vehicle_sysid = 1;
constexpr uint8_t vehicle_compid = 1;          // MAV_COMP_ID_AUTOPILOT1

class Vehicle {
 public:
  using Write = void (*)(const uint8_t* data, uint16_t n);

  // Every member starts at zero: a static Vehicle sits in .bss, with no start-up code and no
  // initial values in flash. begin() sets it up.
  constexpr Vehicle() {}

  // After the parameters are loaded: latches the rates, builds the controller and queues the
  // boot messages. write sends bytes to the ground station.
  void begin(Write write, uint8_t reset_cause) {
    write_ = write;
    if (!params_.loaded()) params_.set_defaults();
    latch_rates();
    tlm_.request(s_heartbeat | s_reset);
    reset_cause_ = reset_cause;
    mimo_ = new (mimo_storage_) Controller(controller_config());
    if (reset_cause & reset_watchdog) {
      flags_ |= link::flag_reset_watchdog;
      texts_.push(t_reset_watchdog);
    } else if (reset_cause & reset_brownout) {
      flags_ |= link::flag_reset_brownout;
      texts_.push(t_reset_brownout);
    } else if (reset_cause & reset_external) {
      texts_.push(t_reset_external);
    } else {
      texts_.push(t_reset_power);
    }
    if (params_.defaulted()) {
      flags_ |= link::flag_params_defaulted;
      texts_.push(t_params_defaults);
    }
  }

  // ---- sensors (called by the HAL before step) ----

  // One MS5837 result; ok = false for a bus error. Depth from the hydrostatic pressure.
  void depth_sample(bool ok, const ms5837::Reading& r, uint32_t d1, uint32_t d2) {
    ok = ok && ms5837::plausible(r, d1, d2);
    depth_health_.sample(ok);
    if (!ok) return;
    depth_ = (static_cast<float>(r.pressure) - surface_) * depth_per_count_;
  }
  void depth_sensor_dead(bool prom_crc_bad) {
    depth_health_.kill();
    if (prom_crc_bad) {
      flags_ |= link::flag_prom_crc_bad;
      texts_.push(t_prom_crc);
    }
  }
  // One gyro z sample (raw MPU-6050 counts at +-500 deg/s); ok = false for a bus error.
  void gyro_sample(bool ok, int16_t raw) {
    gyro_health_.sample(ok);
    if (!ok) return;
    heading_.update(raw, ts_, !sup_.armed(), still_counts_);
  }
  void gyro_sensor_dead() { gyro_health_.kill(); }
  // One ADC reading (0..1023 of 5 V) of the turbidity sensor's output.
  void turbidity_sample(uint16_t counts) {
    turb_sum_ += counts;
    if (counts <= turb_rail_low || counts >= turb_rail_high) turb_window_rail_ = true;
    if (++turb_n_ < turb_window) return;
    turb_at_rail_ = turb_window_rail_;
    turb_ntu_ = (static_cast<float>(turb_sum_) * (5.0f / (1023.0f * turb_window)) - params_[p_turb_ofs_v]) * params_[p_turb_ntu_v];
    // Below the sensor's zero output: a fault or a wrong calibration, not water clearer than clear.
    turb_below_zero_ = control::greater_than_nonnegative(-turb_ntu_, 1.0f);
    turb_valid_ = true;
    turb_sum_ = 0;
    turb_n_ = 0;
    turb_window_rail_ = false;
  }
  float turbidity() const { return turb_ntu_; }

  // ---- received frames ----
  void on_frame(const link::Frame& f, uint32_t now_ms);

  // ---- the control step, once per tick ----
  Thrust step(uint32_t now_ms);

  // Telemetry of this tick (after step).
  void send_telemetry(uint32_t now_ms);

  // ---- what the HAL and the tests look at ----
  ParamStore& params() { return params_; }
  const Supervisor& supervisor() const { return sup_; }
  Mode mode() const { return sup_.mode(); }
  const HeadingEstimator& heading() const { return heading_; }
  float depth() const { return depth_; }
  float depth_setpoint() const { return depth_sp_; }
  float yaw_setpoint() const { return yaw_sp_; }
  const Thrust& thrust() const { return out_; }
  uint16_t flags(uint32_t now_ms) const;
  uint16_t loop_period_ms() const { return period_ms_; }
  // MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN was accepted: the HAL stops petting the watchdog, which
  // resets the vehicle (the same path as a stalled loop).
  bool reboot_requested() const { return reboot_; }
  // The EEPROM writer copies the image of generation g, then reports it written.
  bool eeprom_dirty() const { return eeprom_gen_ != params_.generation(); }
  void eeprom_written(uint8_t g) { eeprom_gen_ = g; }
  const Controller& controller() const {
    return *mimo_;
  }

 private:
  control::MimoConfig<float> controller_config() const;
  void latch_rates();
  void apply_gains();
  void derive();
  Controller& mimo() {
    return *mimo_;
  }
  __attribute__((noinline)) void rebuild_controller() { mimo() = Controller(controller_config()); }
  void neutral_sticks() { surge_ = heave_ = yaw_ = 0.0f; }
  // A MANUAL_CONTROL axis into out: true when in [lo, 1000], or unused (INT16_MAX: neutral).
  static bool stick(int16_t v, int16_t lo, int16_t neutral, int16_t& out) {
    constexpr int16_t axis_unused = 32767;
    out = v == axis_unused ? neutral : v;
    return v == axis_unused || (v >= lo && v <= 1000);
  }
  uint16_t hb_timeout_ms() const { return hb_timeout_ms_; }
  void command(const link::PayloadReader& rd, uint8_t sysid, uint8_t compid, uint32_t now_ms);
  void enter_mode(Mode previous);
  void send_param(uint8_t i);
  void send_text(Text t);
  // Packs in place and hands the frame to one out-of-line emit (the header, CRC and write are
  // then in flash once, not once per message type).
  template <typename Msg>
  void send(const Msg& m) {
    uint8_t buf[link::frame_capacity<Msg>()];
    m.pack(buf + link::header_len);
    emit(buf, Msg::id, Msg::crc_extra, Msg::length);
  }
  // ATTITUDE and LOCAL_POSITION_NED have one wire shape, time_boot_ms u32 and six floats, of
  // which the vehicle fills the third (yaw, z) and the sixth (yaw rate, vz): one packer for both,
  // at ATTITUDE's offsets, which the static_asserts hold LOCAL_POSITION_NED's to.
  using AttitudeLayout = link::Attitude::Layout;
  using PositionLayout = link::LocalPositionNed::Layout;
  static_assert(link::Attitude::length == link::LocalPositionNed::length &&
                    offsetof(AttitudeLayout, time_boot_ms) == offsetof(PositionLayout, time_boot_ms) &&
                    offsetof(AttitudeLayout, yaw) == offsetof(PositionLayout, z) &&
                    offsetof(AttitudeLayout, yawspeed) == offsetof(PositionLayout, vz),
                "ATTITUDE and LOCAL_POSITION_NED: time, and the third and sixth floats, in the same places");
  __attribute__((noinline)) void send_time6(uint8_t id, uint8_t crc_extra, uint32_t t, float third, float sixth) {
    uint8_t buf[link::frame_capacity<link::Attitude>()] = {};
    uint8_t* p = buf + link::header_len;
    link::put_u32(p + offsetof(AttitudeLayout, time_boot_ms), t);
    link::put_float(p + offsetof(AttitudeLayout, yaw), third);
    link::put_float(p + offsetof(AttitudeLayout, yawspeed), sixth);
    emit(buf, id, crc_extra, link::Attitude::length);
  }
  __attribute__((noinline)) void send_named(Named which, float value, uint32_t now_ms) {
    link::NamedValueFloat n;
    n.time_boot_ms = now_ms;
    n.value = value;
    const char* p = flash_nth(named_names, which);
    for (uint8_t i = 0; i < sizeof n.name; ++i) {
      n.name[i] = static_cast<char>(flash_byte(p + i));
      if (n.name[i] == 0) break;  // the rest stays zero
    }
    send(n);
  }
  // SERVO_OUTPUT_RAW: servo1 vertical, servo2 left, servo3 right as 1500 + the command in
  // thrust-command units (the simulator's and the CSV's), truncated: 1000..2000 at the vertical
  // thruster's +-500, 1200..1800 at the rear's +-300. servo4..8 zero (unused).
  __attribute__((noinline)) void send_servos(uint32_t now_ms) {
    using Servos = link::ServoOutputRaw::Layout;
    uint8_t buf[link::frame_capacity<link::ServoOutputRaw>()] = {};
    uint8_t* p = buf + link::header_len;
    link::put_u32(p + offsetof(Servos, time_usec), now_ms * 1000u);
    const float u[3] = {out_.vertical, out_.left, out_.right};
    for (uint8_t i = 0; i < 3; ++i)
      link::put_u16(p + offsetof(Servos, servo_raw) + sizeof(uint16_t) * i,
                    static_cast<uint16_t>(1500 + static_cast<int16_t>(u[i])));
    emit(buf, link::ServoOutputRaw::id, link::ServoOutputRaw::crc_extra, link::ServoOutputRaw::length);
  }
  __attribute__((noinline)) void emit(uint8_t* buf, uint8_t id, uint8_t crc_extra, uint8_t len) {
    write_(buf, link::finish_frame(buf, id, crc_extra, len, seq_++, vehicle_sysid, vehicle_compid));
  }

  Write write_ = nullptr;
  ParamStore params_;
  Supervisor sup_;
  SensorHealth depth_health_;
  SensorHealth gyro_health_;
  HeadingEstimator heading_;
  Experiment exp_;
  TelemetryScheduler tlm_;
  TextQueue texts_;
  Thrust out_;
  float ts_ = 0.0f;  // s, set by latch_rates() like the two below
  float depth_ = 0.0f;
  float depth_sp_ = 0.0f;
  float yaw_sp_ = 0.0f;
  float surge_ = 0.0f;  // manual sticks, command units
  float heave_ = 0.0f;
  float yaw_ = 0.0f;
  uint16_t period_ms_ = 0;
  uint16_t hb_timeout_ms_ = 0;
  int16_t still_counts_ = 0;
  float surface_ = 0.0f;
  float depth_per_count_ = 0.0f;
  float rear_per_stick_ = 0.0f;  // command units per MANUAL_CONTROL count
  float vert_per_stick_ = 0.0f;
  uint16_t flags_ = 0;
  uint8_t param_next_ = 0;  // PARAM_REQUEST_LIST progress
  uint8_t eeprom_gen_ = 0;
  uint8_t exp_axis_ = 0;
  uint8_t seq_ = 0;  // MAVLink sequence of our frames
  uint8_t reset_cause_ = 0;  // MCUSR at reset
  bool have_depth_sp_ = false;  // a setpoint arrived since the last disarm
  bool have_yaw_sp_ = false;
  bool reboot_ = false;
  bool turb_valid_ = false;  // a whole window seen
  bool turb_at_rail_ = false;
  bool turb_below_zero_ = false;
  bool turb_window_rail_ = false;
  uint8_t turb_n_ = 0;
  uint16_t turb_sum_ = 0;
  float turb_ntu_ = 0.0f;

  // Built by begin() (placement new): a member constructed with the object would cost the
  // AVR a second, throw-away construction in the static initialiser.
  alignas(Controller) unsigned char mimo_storage_[sizeof(Controller)] = {};
  Controller* mimo_ = nullptr;
};

// ------------------------------------------------------------------------------------------

inline control::MimoConfig<float> Vehicle::controller_config() const {
  control::MimoConfig<float> c;
  c.heave.kp = params_[p_hv_kp];
  c.heave.ki = params_[p_hv_ki];
  c.heave.ts = ts_;
  c.heave.out_min = -params_[p_vert_max];
  c.heave.out_max = params_[p_vert_max];
  c.yaw.kp = params_[p_yaw_kp];
  c.yaw.ki = params_[p_yaw_ki];
  c.yaw.ts = ts_;
  c.yaw.out_min = -params_[p_rear_max];
  c.yaw.out_max = params_[p_rear_max];
  c.vertical_limit = params_[p_vert_max];
  c.rear_limit = params_[p_rear_max];
  c.heave_to_yaw_ff = params_[p_hv_ff];
  return c;
}

inline void Vehicle::latch_rates() {
  const uint8_t hz = static_cast<uint8_t>(params_[p_ctrl_rate_hz]);
  period_ms_ = static_cast<uint16_t>((1000u + hz / 2u) / hz);
  ts_ = static_cast<float>(period_ms_) * 0.001f;
  tlm_.configure(static_cast<uint8_t>(1000u / period_ms_), static_cast<uint8_t>(params_[p_tlm_hz]));
  derive();
}

// Values derived from parameters, kept so that the per-sample work is one multiply.
inline void Vehicle::derive() {
  hb_timeout_ms_ = static_cast<uint16_t>(params_[p_link_tmo_ms]);
  still_counts_ = static_cast<int16_t>(params_[p_gyro_still] * (1.0f / mpu6050::rad_s_per_lsb) + 0.5f);
  surface_ = params_[p_p_surf_mbar] * 10.0f;                        // 0.1 mbar counts
  depth_per_count_ = 10.0f / (params_[p_water_rho] * 9.80665f);  // m per 0.1 mbar (10 Pa)
  rear_per_stick_ = params_[p_rear_max] * 0.001f;
  vert_per_stick_ = params_[p_vert_max] * 0.002f;
}

inline void Vehicle::apply_gains() {
  mimo().heave().set_gains(params_[p_hv_kp], params_[p_hv_ki]);
  mimo().yaw().set_gains(params_[p_yaw_kp], params_[p_yaw_ki]);
}

inline uint16_t Vehicle::flags(uint32_t now_ms) const {
  uint16_t f = flags_;
  if (sup_.link_lost()) f |= link::flag_link_lost;
  if (depth_health_.fault()) f |= link::flag_depth_fault;
  if (gyro_health_.fault()) f |= link::flag_gyro_fault;
  if (sup_.ascending()) f |= link::flag_ascending;
  if (heading_.bias_valid()) f |= link::flag_bias_valid;
  if (sup_.link_ok(now_ms, hb_timeout_ms())) f |= link::flag_link_ok;
  if (turb_at_rail_) f |= link::flag_turb_rail;
  if (turb_below_zero_) f |= link::flag_turb_range;
  return f;
}

inline void Vehicle::on_frame(const link::Frame& f, uint32_t now_ms) {
  if (f.sysid() == vehicle_sysid) return;  // our own frames echoed, or a clash of ids
  switch (f.msgid()) {
    case link::Heartbeat::id:
      sup_.heartbeat(now_ms);
      break;
    case link::CommandLong::id: {
      // The fields used are read in place, at link::CommandLong's offsets (a full unpack costs
      // the AVR 150 bytes more).
      const link::PayloadReader rd(f.payload(), f.payload_len());
      const uint8_t target = rd.u8(offsetof(link::CommandLong::Layout, target_system));
      if (target == 0 || target == vehicle_sysid) command(rd, f.sysid(), f.compid(), now_ms);
      break;
    }
    case link::ManualControl::id: {
      // x, z, r and target, read in place at link::ManualControl's offsets.
      // x forward, r clockwise: +-1000; z ArduSub-style 0..1000 with 500 neutral, up positive,
      // while the vertical command is positive down. An axis out of its range refuses the
      // message (sticks as they were, and a STATUSTEXT): scaled, it would ask for more than the
      // thruster limits. INT16_MAX, MAVLink's "axis not used", is the axis at neutral.
      using Sticks = link::ManualControl::Layout;
      const link::PayloadReader rd(f.payload(), f.payload_len());
      const uint8_t target = rd.u8(offsetof(Sticks, target));
      if (target != 0 && target != vehicle_sysid) break;
      int16_t x, z, r;
      if (!stick(rd.i16(offsetof(Sticks, x)), -1000, 0, x) || !stick(rd.i16(offsetof(Sticks, z)), 0, 500, z) ||
          !stick(rd.i16(offsetof(Sticks, r)), -1000, 0, r)) {
        texts_.push(t_sticks_refused);
        break;
      }
      surge_ = static_cast<float>(x) * rear_per_stick_;
      yaw_ = static_cast<float>(r) * rear_per_stick_;
      heave_ = static_cast<float>(500 - z) * vert_per_stick_;
      break;
    }
    case link::SetPositionTargetLocalNed::id: {
      // z, yaw, type_mask and target_system, read in place at link::SetPositionTargetLocalNed's
      // offsets.
      using Target = link::SetPositionTargetLocalNed::Layout;
      const link::PayloadReader rd(f.payload(), f.payload_len());
      const uint8_t target = rd.u8(offsetof(Target, target_system));
      if (target != 0 && target != vehicle_sysid) break;
      // A setpoint out of range refuses the message, with a STATUSTEXT, rather than being
      // clamped: a depth of 1e30 m or +inf would become the depth limit (full thrust down), a
      // yaw in degrees a wrong heading. Depth in [0, DEPTH_MAX_M], yaw within +-3 pi (wrapped
      // then). NaN is a field not given (MAVLink's "unchanged"; the station sends it for the
      // setpoint a mission step leaves alone), like its type_mask bit. Only MAV_FRAME_LOCAL_NED
      // says what z and yaw are.
      const uint16_t mask = rd.u16(offsetof(Target, type_mask));
      const float z = rd.f32(offsetof(Target, z)), yaw = rd.f32(offsetof(Target, yaw));
      const bool use_z = (mask & link::position_target_z_ignore) == 0 && z == z;  // NaN compares unequal
      const bool use_yaw = (mask & link::position_target_yaw_ignore) == 0 && yaw == yaw;
      Text refused = text_count;
      if (rd.u8(offsetof(Target, coordinate_frame)) != link::mav_frame_local_ned)
        refused = t_setpoint_frame;
      else if (use_z && !(z >= 0.0f && z <= params_[p_depth_max_m]))
        refused = t_depth_sp_refused;
      else if (use_yaw && !(yaw > -3.0f * pi_f && yaw < 3.0f * pi_f))
        refused = t_yaw_sp_refused;
      if (refused != text_count) {
        texts_.push(refused);
        break;
      }
      if (use_z) {
        depth_sp_ = z;
        have_depth_sp_ = true;
      }
      if (use_yaw) {
        yaw_sp_ = wrap_pi(yaw);
        have_yaw_sp_ = true;
      }
      break;
    }
    case link::ParamRequestList::id:
      param_next_ = 0;
      tlm_.request(s_param);
      break;
    case link::ParamRequestRead::id:
    case link::ParamSet::id: {
      // One reader for both, at each message's offsets: PARAM_SET's param_value, target_system
      // and param_id; PARAM_REQUEST_READ's param_index (-1: by name), target_system and param_id.
      // param_id lies the same distance after target_system in both.
      using Set = link::ParamSet::Layout;
      using Read = link::ParamRequestRead::Layout;
      constexpr unsigned id_after_target =
          static_cast<unsigned>(offsetof(Set, param_id) - offsetof(Set, target_system));
      static_assert(offsetof(Read, param_id) - offsetof(Read, target_system) == id_after_target,
                    "param_id after target_system alike in PARAM_SET and PARAM_REQUEST_READ");
      const link::PayloadReader rd(f.payload(), f.payload_len());
      const bool set = f.msgid() == link::ParamSet::id;
      const uint8_t at = static_cast<uint8_t>(set ? offsetof(Set, target_system) : offsetof(Read, target_system));
      const uint8_t target = rd.u8(at);
      if (target != 0 && target != vehicle_sysid) break;
      decltype(link::ParamSet::param_id) id;
      rd.text(at + id_after_target, id);
      uint8_t i = ParamStore::find(id);
      const int16_t index = rd.i16(offsetof(Read, param_index));
      if (!set && index >= 0) i = index < param_count ? static_cast<uint8_t>(index) : static_cast<uint8_t>(param_count);
      if (i >= param_count) break;  // unknown: no PARAM_VALUE (the station times out)
      if (set && params_.set(i, rd.f32(offsetof(Set, param_value))) == SetResult::accepted) {
        if (i <= p_yaw_ki) apply_gains();
        if (i == p_hv_ff) mimo().set_heave_to_yaw_ff(params_[i]);
        derive();
      }
      send_param(i);  // for a PARAM_SET, the value kept, new or old
      break;
    }
    default:
      break;
  }
}

__attribute__((always_inline)) inline void Vehicle::command(const link::PayloadReader& rd, uint8_t sysid, uint8_t compid, uint32_t now_ms) {
  using Cmd = link::CommandLong::Layout;
  const Mode before = sup_.mode();
  const uint16_t cmd = rd.u16(offsetof(Cmd, command));
  const float param1 = rd.f32(offsetof(Cmd, param));
  uint8_t result = link::mav_result_unsupported;
  const bool link_up = sup_.link_ok(now_ms, hb_timeout_ms());
  // Parameters are taken only as the command defines them: arm 0 or 1, a mode one of ours and
  // whole (5.5 is no mode); anything else (NaN, infinities included) is DENIED, not rounded.
  if (cmd == link::mav_cmd_component_arm_disarm) {
    const bool on = param1 == 1.0f;
    if (!on && param1 != 0.0f) {
      result = link::mav_result_denied;
    } else {
      if (on && !sup_.armed()) latch_rates();
      result = sup_.arm(on, link_up);
    }
  } else if (cmd == link::mav_cmd_do_set_mode) {
    const float m = rd.f32(offsetof(Cmd, param) + sizeof(float));  // param2
    const uint8_t mode = (m >= 0.0f && m < static_cast<float>(link::mode_count)) ? static_cast<uint8_t>(m) : link::mode_count;
    result = mode < link::mode_count && static_cast<float>(mode) == m
                 ? sup_.set_mode(static_cast<Mode>(mode), !depth_health_.fault(), !gyro_health_.fault())
                 : link::mav_result_denied;
  } else if (cmd == link::mav_cmd_preflight_reboot_shutdown) {
    // param1 = 1: reboot the autopilot; only when disarmed, as ArduPilot.
    result = param1 != 1.0f ? link::mav_result_unsupported
             : sup_.armed() ? link::mav_result_temporarily_rejected
                            : link::mav_result_accepted;
    reboot_ = result == link::mav_result_accepted;
  }
  if (sup_.mode() != before) enter_mode(before);
  link::CommandAck a;
  a.command = cmd;
  a.result = result;
  a.target_system = sysid;
  a.target_component = compid;
  send(a);
}

// Mode entries: a hold mode holds the last SET_POSITION_TARGET received since the vehicle was
// disarmed, or else where the vehicle is; arming starts a fresh controller at the latched rate
// and the present gains and limits.
inline void Vehicle::enter_mode(Mode previous) {
  const Mode m = sup_.mode();
  if (previous == Mode::disarmed) {
    rebuild_controller();
    neutral_sticks();
  }
  if (m == Mode::disarmed) have_depth_sp_ = have_yaw_sp_ = false;  // no stale targets next dive
  if (uses_depth(m) && !uses_depth(previous) && !have_depth_sp_) depth_sp_ = depth_;
  if (uses_heading(m) && !uses_heading(previous) && !have_yaw_sp_) yaw_sp_ = heading_.heading();
  if (m == Mode::experiment) {
    exp_axis_ = static_cast<uint8_t>(params_[p_exp_axis]);
    exp_.start(static_cast<Profile>(static_cast<uint8_t>(params_[p_exp_profile])), params_[p_exp_amp],
               static_cast<uint16_t>(params_[p_exp_step_s] / ts_ + 0.5f),
               static_cast<uint32_t>(params_[p_exp_dur_s] / ts_ + 0.5f), static_cast<uint16_t>(params_[p_exp_seed]));
  }
}

__attribute__((noinline)) inline Thrust Vehicle::step(uint32_t now_ms) {
  const Mode before = sup_.mode();
  const uint8_t ev = sup_.tick(sup_.link_ok(now_ms, hb_timeout_ms()), depth_health_.fault(), gyro_health_.fault(),
                               depth_, params_[p_depth_max_m]);
  if (ev & ev_link_lost) texts_.push(t_link_lost);
  if (ev & ev_depth_fault) texts_.push(t_depth_fault);
  if (ev & ev_gyro_fault) texts_.push(t_gyro_fault);
  if (ev & ev_depth_limit) texts_.push(t_depth_limit);
  if (ev & ev_to_manual) neutral_sticks();
  Mode m = sup_.mode();
  if (m == Mode::experiment && exp_.done()) {
    sup_.to_manual();
    neutral_sticks();
    texts_.push(t_exp_done);
    m = Mode::manual;
  }
  if (m != before) enter_mode(before);
  tlm_.tick();
  if (m == Mode::disarmed) {
    out_ = Thrust{};
    return out_;
  }
  bool depth_auto = uses_depth(m);
  const bool yaw_auto = uses_heading(m);
  float heave = heave_, yaw = yaw_, surge = surge_;
  if (m == Mode::experiment) {
    const float u = exp_.next();
    heave = exp_axis_ == 0 ? u : 0.0f;
    yaw = exp_axis_ == 0 ? 0.0f : u;
    surge = 0.0f;
  }
  if (sup_.ascending()) {
    depth_auto = false;
    heave = -params_[p_ascend_cmd];  // up: the vertical command is positive down
  }
  // The loops the mode does not close run in manual, tracking the stick (and the feed-forward,
  // which acts only on a closed yaw loop), so that closing them later is bumpless.
  if (depth_auto) mimo().heave().set_automatic(); else mimo().heave().set_manual(heave);
  if (yaw_auto) mimo().yaw().set_automatic(); else mimo().yaw().set_manual(yaw);
  // The yaw PI gets the heading error wrapped to [-pi, pi) (there is no derivative term to read
  // the measurement), so the vehicle turns the short way.
  // Loops in manual get their true error too: their integrators track the stick against it,
  // which is what makes closing them later bumpless.
  const float yaw_error = wrap_pi(yaw_sp_ - heading_.heading());
  out_ = mimo().update_with_yaw_error(depth_sp_, depth_, yaw_error, surge);
  return out_;
}

inline void Vehicle::send_param(uint8_t i) {
  link::ParamValue v;
  param_name(i, v.param_id);
  v.param_value = params_[i];
  v.param_count = param_count;
  v.param_index = i;
  v.param_type = link::mav_param_type_real32;
  send(v);
}

inline void Vehicle::send_text(Text t) {
  link::Statustext s;
  s.severity = text_of(t, s.text);
  send(s);
}

inline void Vehicle::send_telemetry(uint32_t now_ms) {
  if (!texts_.empty()) tlm_.request(s_status);
  uint8_t sent = 0;
  for (uint8_t s = tlm_.next(sent); s != 0; s = tlm_.next(sent)) {
    switch (s) {
      case s_status: {
        Text t;
        if (texts_.pop(t)) send_text(t);
        if (!texts_.empty()) tlm_.request(s_status);
        break;
      }
      case s_heartbeat: {
        send(link::vehicle_heartbeat(sup_.mode()));
        break;
      }
      case s_param:
        if (param_next_ < param_count) send_param(param_next_++);
        if (param_next_ < param_count) tlm_.request(s_param);
        break;
      case s_attitude:  // yaw and yaw rate; roll and pitch are not measured
        send_time6(link::Attitude::id, link::Attitude::crc_extra, now_ms, heading_.heading(), heading_.rate());
        break;
      case s_position: {  // z = depth (NED, positive down), and the pressure it came from
        send_time6(link::LocalPositionNed::id, link::LocalPositionNed::crc_extra, now_ms, depth_, 0.0f);
        break;
      }
      case s_flags:
        send_named(nv_flags, static_cast<float>(flags(now_ms)), now_ms);
        break;
      case s_reset:
        send_named(nv_reset, static_cast<float>(reset_cause_), now_ms);
        break;
      case s_ctrl: {
        send_servos(now_ms);
        send_named(nv_u_heave, mimo().u_heave(), now_ms);
        send_named(nv_u_yaw, mimo().u_yaw(), now_ms);
        send_named(nv_depth_sp, depth_sp_, now_ms);
        send_named(nv_yaw_sp, yaw_sp_, now_ms);
        if (turb_valid_ && !turb_at_rail_ && !turb_below_zero_) send_named(nv_turb, turb_ntu_, now_ms);
        break;
      }
      default:
        break;
    }
  }
}

}  // namespace fw
}  // namespace microrov

#endif
