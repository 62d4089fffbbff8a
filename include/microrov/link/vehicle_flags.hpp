// The vehicle's NAMED_VALUE_FLOAT "flags": a bit field sent as a float (exact below 2^24), 1 Hz.
// Shared by the firmware, which sets the bits, and the station, which reads them.
#ifndef MICROROV_LINK_VEHICLE_FLAGS_HPP
#define MICROROV_LINK_VEHICLE_FLAGS_HPP

#include <stdint.h>

namespace microrov {
namespace link {

enum VehicleFlag : uint16_t {
  flag_params_defaulted = 1 << 0,  // EEPROM image bad at boot: defaults in use
  flag_link_lost = 1 << 1,         // link failsafe since the last arming
  flag_depth_fault = 1 << 2,
  flag_gyro_fault = 1 << 3,
  flag_ascending = 1 << 4,         // past DEPTH_MAX_M
  flag_reset_watchdog = 1 << 5,    // the last reset was the watchdog's
  flag_reset_brownout = 1 << 6,
  flag_bias_valid = 1 << 7,        // a gyro bias has been estimated
  flag_prom_crc_bad = 1 << 8,
  flag_link_ok = 1 << 9,           // a ground-station heartbeat within LINK_TMO_MS
  flag_turb_rail = 1 << 10,        // the turbidity sensor's output at a rail: no "turb" sent
  flag_turb_range = 1 << 11,       // its output below its zero (more than 1 NTU): no "turb" sent
};

}  // namespace link
}  // namespace microrov

#endif
