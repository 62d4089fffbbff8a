// The MPU-6050 IMU at 0x68: a register file with WHO_AM_I (0x75) = 0x68, PWR_MGMT_1 (reset
// 0x40, asleep), GYRO_CONFIG full scale, auto-increment on burst reads and writes. GYRO_ZOUT
// is the harness's yaw rate at 131 LSB per deg/s (for FS_SEL 0; halved per FS_SEL step), zero
// while asleep. Sensor registers are latched at the START of a read, so a burst is consistent.
#pragma once

#include <array>
#include <cstdint>

#include "microrov/fil/i2c_slave.hpp"

namespace microrov::fil {

class Mpu6050 : public I2cSlave {
 public:
  explicit Mpu6050(Emulator& emu);

  // Positive: positive yaw rate of the vehicle (z down).
  void set_yaw_rate(double rad_s) { yaw_rate_rad_s_ = rad_s; }
  std::uint8_t reg(std::uint8_t address) const { return regs_[address & 0x7F]; }
  // GYRO_ZOUT for a rate at the current full scale, saturated to int16.
  std::int16_t gyro_z_counts(double rad_s) const;

 protected:
  void on_start(bool read) override;
  void on_write(std::uint8_t byte) override;
  std::uint8_t on_read() override;

 private:
  void reset_registers();
  void latch_sensors();

  std::array<std::uint8_t, 128> regs_{};
  std::uint8_t pointer_ = 0;
  bool pointer_pending_ = false;
  double yaw_rate_rad_s_ = 0.0;
};

}  // namespace microrov::fil
