// The two I2C sensors on the vehicle's bus.
#ifndef MICROROV_FW_AVR_SENSORS_HPP
#define MICROROV_FW_AVR_SENSORS_HPP

#include <stdint.h>

#include "../logic/ms5837.hpp"

namespace microrov {
namespace fw {
namespace hal {

enum class SensorStart : uint8_t { ok, absent, prom_crc_bad };

// MS5837-30BA: reset, PROM (CRC-4 checked), then a temperature conversion is left running for
// the first tick to read.
SensorStart depth_sensor_begin();
// Once per control tick: reads the conversion started at the previous tick and starts the next
// (pressure, with a temperature conversion every 16th tick instead). Returns true when a new
// pressure reading is in r (ok tells a bus failure apart); false on a temperature tick.
bool depth_sensor_poll(bool& ok, ms5837::Reading& r, uint32_t& d1, uint32_t& d2);

// MPU-6050: WHO_AM_I, wake-up, 44 Hz low-pass, +-250 deg/s.
bool gyro_begin();
bool gyro_read_z(int16_t& raw);

}  // namespace hal
}  // namespace fw
}  // namespace microrov

#endif
