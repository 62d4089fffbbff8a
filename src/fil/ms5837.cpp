#include "microrov/fil/ms5837.hpp"

#include <cmath>

namespace microrov::fil {

namespace {

// Conversion time (max) per OSR index 0..5 (256 .. 8192), datasheet, in microseconds.
constexpr double conversion_us[6] = {600, 1170, 2280, 4540, 9040, 18080};

}  // namespace

Ms5837Reading ms5837_compensate(const Ms5837Prom& c, std::uint32_t d1, std::uint32_t d2) {
  // First order (datasheet, 30BA).
  const std::int64_t dt = static_cast<std::int64_t>(d2) - static_cast<std::int64_t>(c[5]) * 256;
  const std::int64_t temp = 2000 + dt * c[6] / 8388608LL;
  std::int64_t off = static_cast<std::int64_t>(c[2]) * 65536 + (static_cast<std::int64_t>(c[4]) * dt) / 128;
  std::int64_t sens = static_cast<std::int64_t>(c[1]) * 32768 + (static_cast<std::int64_t>(c[3]) * dt) / 256;
  // Second order.
  std::int64_t ti = 0, offi = 0, sensi = 0;
  if (temp < 2000) {
    ti = 3 * dt * dt / 8589934592LL;
    offi = 3 * (temp - 2000) * (temp - 2000) / 2;
    sensi = 5 * (temp - 2000) * (temp - 2000) / 8;
    if (temp < -1500) {
      offi += 7 * (temp + 1500) * (temp + 1500);
      sensi += 4 * (temp + 1500) * (temp + 1500);
    }
  } else {
    ti = 2 * dt * dt / 137438953472LL;
    offi = (temp - 2000) * (temp - 2000) / 16;
  }
  off -= offi;
  sens -= sensi;
  const std::int64_t p = (static_cast<std::int64_t>(d1) * sens / 2097152 - off) / 8192;
  return {static_cast<std::int32_t>(p), static_cast<std::int32_t>(temp - ti)};
}

std::uint8_t ms5837_crc4(const Ms5837Prom& prom) {
  std::uint16_t w[8];
  for (int i = 0; i < 7; ++i) w[i] = prom[static_cast<std::size_t>(i)];
  w[0] &= 0x0FFF;
  w[7] = 0;
  std::uint16_t rem = 0;
  for (int i = 0; i < 16; ++i) {
    rem ^= (i % 2 == 1) ? static_cast<std::uint16_t>(w[i >> 1] & 0x00FF) : static_cast<std::uint16_t>(w[i >> 1] >> 8);
    for (int bit = 8; bit > 0; --bit)
      rem = (rem & 0x8000) ? static_cast<std::uint16_t>((rem << 1) ^ 0x3000) : static_cast<std::uint16_t>(rem << 1);
  }
  return static_cast<std::uint8_t>((rem >> 12) & 0x0F);
}

Ms5837Prom ms5837_default_prom() {
  // Word 0: CRC and the 30BA's product id; C1..C6 the datasheet's typical calibration.
  Ms5837Prom p{0x001A, 34982, 36352, 20328, 22354, 26646, 26146};
  p[0] = static_cast<std::uint16_t>((p[0] & 0x0FFF) | (ms5837_crc4(p) << 12));
  return p;
}

Ms5837Codes ms5837_codes(const Ms5837Prom& c, double pressure_mbar, double temperature_c) {
  // D2: the smallest code whose second-order temperature reaches the target (to 0.01 degC);
  // the compensated temperature increases with D2 over the sensor's range.
  const std::int64_t target_t = std::llround(temperature_c * 100.0);
  std::uint32_t lo2 = 0, hi2 = 0xFFFFFF;
  while (lo2 < hi2) {
    const std::uint32_t mid = lo2 + (hi2 - lo2) / 2;
    if (ms5837_compensate(c, 0, mid).temperature_centideg < target_t) lo2 = mid + 1;
    else hi2 = mid;
  }
  const std::uint32_t best_d2 = lo2;
  // D1: the smallest code compensating to the nearest 0.1 mbar (pressure increases with D1).
  const std::uint32_t d2 = best_d2;
  const std::int64_t target_p = std::llround(pressure_mbar * 10.0);
  std::uint32_t lo = 0, hi = 0xFFFFFF;
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (ms5837_compensate(c, mid, d2).pressure_decimbar < target_p) lo = mid + 1;
    else hi = mid;
  }
  return {lo, d2};
}

Ms5837::Ms5837(Emulator& emu, const Ms5837Prom& prom) : I2cSlave(emu, 0x76), prom_(prom) {}

void Ms5837::set_conditions(double pressure_mbar, double temperature_c) {
  pressure_mbar_ = pressure_mbar;
  temperature_c_ = temperature_c;
}

void Ms5837::on_start(bool read) {
  command_pending_ = !read;
  out_pos_ = 0;
}

void Ms5837::on_write(std::uint8_t b) {
  if (!command_pending_) return;  // the sensor takes one command byte per transaction
  command_pending_ = false;
  out_len_ = 0;
  if (b == 0x1E) {  // reset
    adc_valid_ = false;
    adc_ = 0;
  } else if (b >= 0xA0 && b <= 0xAE && (b & 1) == 0) {
    const std::uint16_t w = prom_[static_cast<std::size_t>((b - 0xA0) / 2)];
    out_[0] = static_cast<std::uint8_t>(w >> 8);
    out_[1] = static_cast<std::uint8_t>(w);
    out_len_ = 2;
  } else if ((b & 0xE0) == 0x40 && (b & 0x0F) <= 0x0A && (b & 1) == 0) {
    const int osr = (b & 0x0F) / 2;
    const Ms5837Codes codes = ms5837_codes(prom_, pressure_mbar_, temperature_c_);
    adc_ = (b & 0x10) ? codes.d2 : codes.d1;
    adc_valid_ = true;
    ready_cycle_ = emulator().cycle() + static_cast<std::uint64_t>(conversion_us[osr] * (cpu_hz / 1e6));
    ++conversions_;
  } else if (b == 0x00) {
    // ADC read: 0 unless a conversion has completed; a conversion is read once.
    const bool done = adc_valid_ && emulator().cycle() >= ready_cycle_;
    const std::uint32_t v = done ? adc_ : 0;
    if (done) adc_valid_ = false;
    out_[0] = static_cast<std::uint8_t>(v >> 16);
    out_[1] = static_cast<std::uint8_t>(v >> 8);
    out_[2] = static_cast<std::uint8_t>(v);
    out_len_ = 3;
  }
}

std::uint8_t Ms5837::on_read() { return out_pos_ < out_len_ ? out_[out_pos_++] : 0x00; }

void Ms5837::on_stop() { command_pending_ = true; }

}  // namespace microrov::fil
