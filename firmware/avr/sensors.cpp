// MS5837-30BA and MPU-6050 over the TWI master. The pressure sensor converts while the loop
// waits for the next tick (OSR 1024 needs 2.5 ms; the shortest tick, 100 Hz, is 10 ms), so no
// conversion time is spent waiting.
#include "sensors.hpp"

#include "../logic/heading.hpp"
#include "hal.hpp"

namespace microrov {
namespace fw {
namespace hal {
namespace {
ms5837::Calibration calibration;
uint32_t last_d2;
uint8_t tick_count;
bool pending_d2;

bool command(uint8_t c) { return twi_write(ms5837::i2c_address, &c, 1); }
bool read_adc(uint32_t& v) {
  uint8_t b[3];
  if (!twi_read_regs(ms5837::i2c_address, ms5837::cmd_adc_read, b, 3)) return false;
  v = (static_cast<uint32_t>(b[0]) << 16) | (static_cast<uint16_t>(b[1]) << 8) | b[2];
  return true;
}
}  // namespace

SensorStart depth_sensor_begin() {
  if (!command(ms5837::cmd_reset)) return SensorStart::absent;
  delay_ms(10);  // PROM reload after reset: 2.8 ms at most
  uint16_t prom[7];
  for (uint8_t i = 0; i < 7; ++i) {
    uint8_t b[2];
    if (!twi_read_regs(ms5837::i2c_address, static_cast<uint8_t>(ms5837::cmd_prom_read + 2 * i), b, 2))
      return SensorStart::absent;
    prom[i] = static_cast<uint16_t>((b[0] << 8) | b[1]);
  }
  if (!ms5837::prom_ok(prom)) return SensorStart::prom_crc_bad;
  calibration.set(prom);
  // A temperature conversion first: the first tick reads it, the second has a pressure.
  pending_d2 = true;
  return command(ms5837::cmd_convert_d2_osr1024) ? SensorStart::ok : SensorStart::absent;
}

bool depth_sensor_poll(bool& ok, ms5837::Reading& r, uint32_t& d1, uint32_t& d2) {
  const bool was_d2 = pending_d2;
  uint32_t v = 0;
  ok = read_adc(v);
  if (ok && was_d2) last_d2 = v;
  pending_d2 = ++tick_count % 16 == 0;
  if (!command(pending_d2 ? ms5837::cmd_convert_d2_osr1024 : ms5837::cmd_convert_d1_osr1024)) ok = false;
  if (was_d2 && ok) return false;
  d1 = v;
  d2 = last_d2;
  if (ok) r = calibration.compensate(d1, d2);
  return true;
}

bool gyro_begin() {
  uint8_t id = 0;
  return twi_read_regs(mpu6050::i2c_address, mpu6050::reg_who_am_i, &id, 1) && id == mpu6050::who_am_i &&
         twi_write_reg(mpu6050::i2c_address, mpu6050::reg_pwr_mgmt_1, mpu6050::clock_pll_x) &&
         twi_write_reg(mpu6050::i2c_address, mpu6050::reg_config, mpu6050::dlpf_44hz) &&
         twi_write_reg(mpu6050::i2c_address, mpu6050::reg_gyro_config, mpu6050::fs_250dps);
}

bool gyro_read_z(int16_t& raw) {
  uint8_t b[2];
  if (!twi_read_regs(mpu6050::i2c_address, mpu6050::reg_gyro_zout_h, b, 2)) return false;
  raw = static_cast<int16_t>((b[0] << 8) | b[1]);
  return true;
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov
