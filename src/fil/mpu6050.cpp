#include "microrov/fil/mpu6050.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace microrov::fil {

namespace {
constexpr std::uint8_t gyro_config = 0x1B, accel_config = 0x1C, sensors_first = 0x3B, gyro_zout_h = 0x47,
                       sensors_last = 0x48, pwr_mgmt_1 = 0x6B, who_am_i = 0x75;

void put16(std::array<std::uint8_t, 128>& r, std::uint8_t at, std::int16_t v) {
  r[at] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8);
  r[at + 1u] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v));
}
}  // namespace

Mpu6050::Mpu6050(Emulator& emu) : I2cSlave(emu, 0x68) { reset_registers(); }

void Mpu6050::reset_registers() {
  regs_.fill(0);
  regs_[pwr_mgmt_1] = 0x40;  // asleep after power-on
  regs_[who_am_i] = 0x68;
}

std::int16_t Mpu6050::gyro_z_counts(double rad_s) const {
  const int fs_sel = (regs_[gyro_config] >> 3) & 3;
  const double lsb_per_deg_s = 131.0 / static_cast<double>(1 << fs_sel);
  const double counts = std::round(rad_s * 180.0 / std::numbers::pi * lsb_per_deg_s);
  return static_cast<std::int16_t>(std::clamp(counts, -32768.0, 32767.0));
}

void Mpu6050::latch_sensors() {
  if (regs_[pwr_mgmt_1] & 0x40) {
    for (std::uint8_t a = sensors_first; a <= sensors_last; ++a) regs_[a] = 0;
    return;
  }
  const int afs_sel = (regs_[accel_config] >> 3) & 3;
  put16(regs_, sensors_first, 0);
  put16(regs_, sensors_first + 2, 0);
  put16(regs_, sensors_first + 4, static_cast<std::int16_t>(16384 >> afs_sel));  // 1 g, level
  put16(regs_, 0x41, static_cast<std::int16_t>((15.0 - 36.53) * 340.0));           // 15 degC
  put16(regs_, 0x43, 0);
  put16(regs_, 0x45, 0);
  put16(regs_, gyro_zout_h, gyro_z_counts(yaw_rate_rad_s_));
}

void Mpu6050::on_start(bool read) {
  pointer_pending_ = !read;
  if (read) latch_sensors();
}

void Mpu6050::on_write(std::uint8_t b) {
  if (pointer_pending_) {
    pointer_ = b & 0x7F;
    pointer_pending_ = false;
    return;
  }
  const std::uint8_t a = pointer_;
  pointer_ = static_cast<std::uint8_t>((pointer_ + 1) & 0x7F);
  if ((a >= sensors_first && a <= 0x60) || a == who_am_i) return;  // read-only
  if (a == pwr_mgmt_1 && (b & 0x80)) {
    reset_registers();
    return;
  }
  regs_[a] = b;
}

std::uint8_t Mpu6050::on_read() {
  const std::uint8_t v = regs_[pointer_];
  pointer_ = static_cast<std::uint8_t>((pointer_ + 1) & 0x7F);
  return v;
}

}  // namespace microrov::fil
