// The vehicle's parameters: names, defaults and ranges (one table, in flash), the values in RAM,
// and their EEPROM image with magic, version and CRC. A PARAM_SET outside the range, NaN or
// infinite, or not whole for an integer parameter, is refused and the old value kept.
//
// EEPROM image (little-endian, from address 0):
//   0  u16 magic 0x524D ("MR")   2  u8 version   3  u8 count
//   4  f32 value[count]          4 + 4 count  u16 CRC-16/MCRF4XX over bytes 0 .. 3 + 4 count
// Anything that does not check out (magic, version, count, CRC, a value out of its range) gives
// the defaults, and `defaulted()` says so for the telemetry flag and STATUSTEXT.
#ifndef MICROROV_FW_PARAMS_HPP
#define MICROROV_FW_PARAMS_HPP

#include <stdint.h>

#include "flash.hpp"
#include "microrov/link/crc.hpp"
#include "microrov/link/wire.hpp"

namespace microrov {
namespace fw {

enum Param : uint8_t {
  p_hv_kp,
  p_hv_ki,
  p_yaw_kp,
  p_yaw_ki,
  p_vert_max,
  p_rear_max,
  p_hv_ff,
  p_ctrl_rate_hz,
  p_tlm_hz,
  p_link_tmo_ms,
  p_depth_max_m,
  p_ascend_cmd,
  p_p_surf_mbar,
  p_water_rho,
  p_gyro_still,
  p_exp_profile,
  p_exp_axis,
  p_exp_amp,
  p_exp_step_s,
  p_exp_dur_s,
  p_exp_seed,
  p_turb_ntu_v,
  p_turb_ofs_v,
  p_thr_mode,
  p_srv_rate_hz,
  p_srv_min_us,
  p_srv_max_us,
  p_srv_db_us,
  p_srv_rev_v,
  p_srv_rev_l,
  p_srv_rev_r,
  param_count
};

struct ParamInfo {
  float def;
  float min;
  float max;
  uint8_t integer;  // 1: only whole values
};

// Names (MAVLink param_id) NUL-separated in Param order: packed, they take half the flash of
// char[16] fields.
static const char param_names[] FW_FLASH =
    "HV_KP\0HV_KI\0YAW_KP\0YAW_KI\0VERT_MAX\0REAR_MAX\0HV_FF\0CTRL_RATE_HZ\0TLM_HZ\0"
    "LINK_TMO_MS\0DEPTH_MAX_M\0ASCEND_CMD\0P_SURF_MBAR\0WATER_RHO\0GYRO_STILL\0EXP_PROFILE\0EXP_AXIS\0"
    "EXP_AMP\0EXP_STEP_S\0EXP_DUR_S\0EXP_SEED\0TURB_NTU_V\0TURB_OFS_V\0"
    "THR_MODE\0SRV_RATE_HZ\0SRV_MIN_US\0SRV_MAX_US\0SRV_DB_US\0SRV_REV_V\0SRV_REV_L\0SRV_REV_R";

// Gains: the paper's MPA heave gains (400, 104) and its yaw gains (270, 65), command units per m
// and per rad. Limits: the thrusters' command ranges (data/vehicle/microrov.toml).
static const ParamInfo param_table[param_count] FW_FLASH = {
    {400.0f, 0.0f, 2000.0f, 0},    // HV_KP (heave)
    {104.0f, 0.0f, 1000.0f, 0},    // HV_KI
    {270.0f, 0.0f, 2000.0f, 0},    // YAW_KP
    {65.0f, 0.0f, 1000.0f, 0},     // YAW_KI
    {500.0f, 0.0f, 500.0f, 0},     // VERT_MAX, units: vertical command limit
    {300.0f, 0.0f, 300.0f, 0},     // REAR_MAX, units: per rear thruster
    {0.0f, -2.0f, 2.0f, 0},        // HV_FF: heave -> yaw feed-forward
    {50.0f, 10.0f, 100.0f, 1},     // CTRL_RATE_HZ
    {10.0f, 1.0f, 50.0f, 1},       // TLM_HZ
    {2200.0f, 1100.0f, 10000.0f, 1},  // LINK_TMO_MS: 1 Hz beats; one lost (a bad byte) is no loss, two: neutral 0.2 s later
    {5.0f, 0.2f, 30.0f, 0},        // DEPTH_MAX_M
    {250.0f, 0.0f, 500.0f, 0},     // ASCEND_CMD, units up on the vertical thruster past DEPTH_MAX_M
    {1013.25f, 500.0f, 1200.0f, 0},  // P_SURF_MBAR, pressure at zero depth
    {997.0f, 990.0f, 1050.0f, 0},  // WATER_RHO, kg/m^3
    {0.02f, 0.001f, 0.5f, 0},      // GYRO_STILL, rad/s: max - min of a bias window to call it still
    {0.0f, 0.0f, 1.0f, 1},         // EXP_PROFILE: 0 multistep, 1 PRBS
    {0.0f, 0.0f, 1.0f, 1},         // EXP_AXIS: 0 heave (vertical), 1 yaw (differential)
    {100.0f, 0.0f, 500.0f, 0},     // EXP_AMP, units
    {1.0f, 0.02f, 60.0f, 0},       // EXP_STEP_S, s: multistep hold time, PRBS clock period
    {60.0f, 1.0f, 600.0f, 0},      // EXP_DUR_S, s
    {1.0f, 1.0f, 65535.0f, 1},     // EXP_SEED
    {25.0f, 0.1f, 1000.0f, 0},     // TURB_NTU_V: turbidity sensor calibration, NTU per volt
    {0.1f, -1.0f, 5.0f, 0},        // TURB_OFS_V: its output at 0 NTU, V
    {0.0f, 0.0f, 1.0f, 1},         // THR_MODE: 0 H-bridges (PWM + direction), 1 ESCs (servo pulses)
    {50.0f, 50.0f, 400.0f, 1},     // SRV_RATE_HZ: servo pulses per second
    {1100.0f, 1000.0f, 1500.0f, 1},  // SRV_MIN_US: pulse at full reverse, us
    {1900.0f, 1500.0f, 2000.0f, 1},  // SRV_MAX_US: pulse at full forward, us
    {0.0f, 0.0f, 100.0f, 1},       // SRV_DB_US: the ESC's dead band either side of 1500 us, skipped
    {0.0f, 0.0f, 1.0f, 1},         // SRV_REV_V: 1 reverses the vertical ESC
    {0.0f, 0.0f, 1.0f, 1},         // SRV_REV_L: 1 reverses the left ESC
    {0.0f, 0.0f, 1.0f, 1},         // SRV_REV_R: 1 reverses the right ESC
};

inline ParamInfo param_info(uint8_t i) {
  ParamInfo p;
  flash_copy(&p, &param_table[i], sizeof p);
  return p;
}

// The name of parameter i, NUL-padded into out (as param_id wants it).
inline void param_name(uint8_t i, char (&out)[16]) {
  const char* p = flash_nth(param_names, i);
  uint8_t n = 0;
  for (char c; n < 16 && (c = static_cast<char>(flash_byte(p + n))) != 0; ++n) out[n] = c;
  for (; n < 16; ++n) out[n] = 0;
}

constexpr uint16_t param_magic = 0x524D;
constexpr uint8_t param_version = 3;  // 2: the turbidity calibration added, 3: the servo outputs
constexpr uint16_t param_image_size = 4 + 4 * param_count + 2;

enum class SetResult : uint8_t { accepted, unknown, rejected };

class ParamStore {
 public:
  // constexpr and all zero, so that a static store costs no start-up code; load() or
  // set_defaults() fills it.
  constexpr ParamStore() {}

  void set_defaults() {
    for (uint8_t i = 0; i < param_count; ++i) v_[i] = param_info(i).def;
    update_crc();
    loaded_ = true;
  }

  // Takes the EEPROM image (param_image_size bytes); false (and the defaults) when it is bad.
  bool load(const uint8_t* img) {
    const link::PayloadReader r(img, param_image_size);
    bool ok = r.u16(0) == param_magic && img[2] == param_version && img[3] == param_count &&
              r.u16(param_image_size - 2) == link::crc_calculate(img, param_image_size - 2);
    for (uint8_t i = 0; ok && i < param_count; ++i) ok = valid(i, r.f32(4u + 4u * i));
    if (ok) {
      for (uint8_t i = 0; i < param_count; ++i) v_[i] = r.f32(4u + 4u * i);
      update_crc();
    } else {
      set_defaults();
    }
    defaulted_ = !ok;
    loaded_ = true;
    return ok;
  }

  // Byte k of the image of the current values: the EEPROM writer copies it a byte at a time.
  uint8_t image_byte(uint16_t k) const {
    if (k < 2) return static_cast<uint8_t>(param_magic >> (8 * k));
    if (k == 2) return param_version;
    if (k == 3) return param_count;
    if (k < param_image_size - 2) return value_byte(static_cast<uint16_t>(k - 4));
    return static_cast<uint8_t>(crc_ >> (8 * (k - (param_image_size - 2))));
  }
  void image(uint8_t* out) const {
    for (uint16_t k = 0; k < param_image_size; ++k) out[k] = image_byte(k);
  }

  static bool valid(uint8_t i, float v) {
    const ParamInfo p = param_info(i);
    if (!(v >= p.min && v <= p.max)) return false;  // also false for NaN
    return !p.integer || static_cast<float>(static_cast<int32_t>(v)) == v;
  }

  SetResult set(uint8_t i, float v) {
    if (i >= param_count) return SetResult::unknown;
    if (!valid(i, v)) return SetResult::rejected;
    v_[i] = v;
    update_crc();
    ++generation_;
    return SetResult::accepted;
  }

  // Index of a param_id (16 characters, NUL-padded or not), or param_count when unknown.
  static uint8_t find(const char (&id)[16]) {
    const char* p = param_names;
    for (uint8_t i = 0; i < param_count; ++i) {
      uint8_t k = 0;
      while (k < 16 && id[k] != 0 && static_cast<char>(flash_byte(p + k)) == id[k]) ++k;
      const bool id_ended = k == 16 || id[k] == 0;
      if (id_ended && flash_byte(p + k) == 0) return i;
      while (flash_byte(p++) != 0) {
      }
    }
    return param_count;
  }

  float get(uint8_t i) const { return v_[i]; }
  float operator[](uint8_t i) const { return v_[i]; }
  bool defaulted() const { return defaulted_; }
  bool loaded() const { return loaded_; }
  uint8_t generation() const { return generation_; }  // changes with every accepted set

 private:
  uint8_t value_byte(uint16_t k) const { return static_cast<uint8_t>(link::float_bits(v_[k / 4]) >> (8 * (k % 4))); }
  void update_crc() {
    uint16_t crc = 0xFFFF;
    for (uint16_t k = 0; k < param_image_size - 2; ++k) crc = link::crc_accumulate(image_byte(k), crc);
    crc_ = crc;
  }

  float v_[param_count] = {};
  uint16_t crc_ = 0;
  bool defaulted_ = false;
  bool loaded_ = false;
  uint8_t generation_ = 0;
};

}  // namespace fw
}  // namespace microrov

#endif
