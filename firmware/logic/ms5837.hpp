// MS5837-30BA pressure sensor: the PROM check (CRC-4 of application note AN520, in the MS5837's
// layout) and the datasheet's first- and second-order compensation, twice: in integers exactly
// as the datasheet's flow chart (divisions by 2^n as arithmetic shifts, floor, which gives the
// example's TEMP = 1981), and in float for the firmware.
#ifndef MICROROV_FW_MS5837_HPP
#define MICROROV_FW_MS5837_HPP

#include <stdint.h>

namespace microrov {
namespace fw {
namespace ms5837 {

constexpr uint8_t i2c_address = 0x76;
constexpr uint8_t cmd_reset = 0x1E;
constexpr uint8_t cmd_adc_read = 0x00;
constexpr uint8_t cmd_prom_read = 0xA0;  // + 2 * word, word 0..6
constexpr uint8_t cmd_convert_d1_osr1024 = 0x44;
constexpr uint8_t cmd_convert_d2_osr1024 = 0x54;
constexpr uint8_t conversion_ms = 3;  // OSR 1024: 2.5 ms at most

// CRC-4 of AN520 over eight 16-bit words, high byte first, the CRC bits already zeroed.
inline uint8_t crc4_words(const uint16_t (&words)[8]) {
  uint16_t rem = 0;
  for (uint8_t i = 0; i < 16; ++i) {
    const uint16_t word = words[i >> 1];
    rem ^= (i & 1) ? static_cast<uint16_t>(word & 0x00FF) : static_cast<uint16_t>(word >> 8);
    for (uint8_t b = 0; b < 8; ++b)
      rem = (rem & 0x8000) ? static_cast<uint16_t>((rem << 1) ^ 0x3000) : static_cast<uint16_t>(rem << 1);
  }
  return static_cast<uint8_t>((rem >> 12) & 0x0F);
}

// The MS5837 keeps its CRC in bits 15..12 of PROM word 0 and has no word 7 (taken as zero).
inline uint8_t crc4(const uint16_t (&prom)[7]) {
  uint16_t w[8];
  for (uint8_t i = 0; i < 7; ++i) w[i] = prom[i];
  w[0] &= 0x0FFF;
  w[7] = 0;
  return crc4_words(w);
}

inline bool prom_ok(const uint16_t (&prom)[7]) { return crc4(prom) == (prom[0] >> 12); }

struct Reading {
  int32_t temp;      // 0.01 degC
  int32_t pressure;  // 0.1 mbar (30BA resolution)
};

// (a b) / 2^n rounded down: one out-of-line helper, so the AVR carries the 64-bit multiply
// and shift once instead of at every term.
__attribute__((noinline)) inline int64_t mul_shr(int64_t a, int64_t b, uint8_t n) { return (a * b) >> n; }

// prom[1..6] = C1..C6; d1, d2 the 24-bit ADC values. second_order = false stops after the
// first-order step (the datasheet's example values). The datasheet's integer arithmetic, bit for
// bit: the reference that compensate() below is tested against.
inline Reading compensate_exact(const uint16_t (&prom)[7], uint32_t d1, uint32_t d2, bool second_order = true) {
  const int32_t dt = static_cast<int32_t>(d2) - (static_cast<int32_t>(prom[5]) << 8);
  int32_t temp = 2000 + static_cast<int32_t>(mul_shr(dt, prom[6], 23));
  int64_t off = static_cast<int64_t>(prom[2]) * 65536 + mul_shr(prom[4], dt, 7);
  int64_t sens = static_cast<int64_t>(prom[1]) * 32768 + mul_shr(prom[3], dt, 8);
  if (second_order) {
    // |TEMP - 2000| <= 6500 for any 24-bit D2 the plausibility check lets through later, so the
    // squares and OFFi, SENSi fit 32 bits; only Ti needs dT^2 in 64.
    const int32_t t20 = temp - 2000;
    const int32_t t20sq = t20 * t20;
    int32_t offi, sensi, ti;
    if (temp < 2000) {  // low temperature
      ti = static_cast<int32_t>(mul_shr(3 * static_cast<int64_t>(dt), dt, 33));
      offi = (3 * t20sq) >> 1;
      sensi = (5 * t20sq) >> 3;
      if (temp < -1500) {  // very low temperature
        const int32_t t15 = (temp + 1500) * (temp + 1500);
        offi += 7 * t15;
        sensi += 4 * t15;
      }
    } else {  // high temperature
      ti = static_cast<int32_t>(mul_shr(2 * static_cast<int64_t>(dt), dt, 37));
      offi = t20sq >> 4;
      sensi = 0;
    }
    off -= offi;
    sens -= sensi;
    temp -= ti;
  }
  Reading r;
  r.temp = temp;
  r.pressure = static_cast<int32_t>(mul_shr(mul_shr(d1, sens, 21) - off, 1, 13));
  return r;
}

// The same equations in single precision, as the firmware runs them (the 64-bit integer version
// costs the AVR about 1 KB more flash), with the PROM's scaled coefficients computed once. The
// worst rounding (D1 SENS and OFF near 2^31, 24-bit mantissas) is under 0.1 of a count, so the
// result is within one count (0.1 mbar, 0.01 degC) of compensate_exact(); the tests check that
// over the sensor's range.
class Calibration {
 public:
  void set(const uint16_t (&prom)[7]) {
    sens_t1_ = static_cast<float>(prom[1]) * 32768.0f;
    off_t1_ = static_cast<float>(prom[2]) * 65536.0f;
    tcs_ = static_cast<float>(prom[3]) * (1.0f / 256.0f);
    tco_ = static_cast<float>(prom[4]) * (1.0f / 128.0f);
    tref_ = static_cast<int32_t>(prom[5]) << 8;
    tempsens_ = static_cast<float>(prom[6]) * (1.0f / 8388608.0f);
  }

  Reading compensate(uint32_t d1, uint32_t d2) const {
    const float dt = static_cast<float>(static_cast<int32_t>(d2) - tref_);
    // First-order TEMP rounded down as the datasheet's integer division does: the second-order
    // terms square it, so its fraction would cost a count of pressure in the cold.
    float temp = 2000.0f + dt * tempsens_;
    const float whole = static_cast<float>(static_cast<int32_t>(temp));
    temp = whole > temp ? whole - 1.0f : whole;
    float off = off_t1_ + tco_ * dt;
    float sens = sens_t1_ + tcs_ * dt;
    const float t20 = temp - 2000.0f;
    const float t20sq = t20 * t20;
    if (t20 < 0.0f) {  // low temperature
      temp -= dt * dt * (3.0f / 8589934592.0f);
      off -= 1.5f * t20sq;
      sens -= 0.625f * t20sq;
      // The datasheet's "very low temperature" terms (TEMP < -15 degC) are left out: liquid
      // water is never that cold, and plausible() rejects such a reading (compensate_exact
      // keeps them).
    } else {  // high temperature
      temp -= dt * dt * (2.0f / 137438953472.0f);
      off -= t20sq * (1.0f / 16.0f);
    }
    Reading r;
    r.temp = static_cast<int32_t>(temp + (temp < 0.0f ? -0.5f : 0.5f));
    r.pressure = static_cast<int32_t>((static_cast<float>(d1) * sens * (1.0f / 2097152.0f) - off) * (1.0f / 8192.0f) + 0.5f);
    return r;
  }

 private:
  float sens_t1_ = 0.0f;
  float off_t1_ = 0.0f;
  float tcs_ = 0.0f;
  float tco_ = 0.0f;
  float tempsens_ = 0.0f;
  int32_t tref_ = 0;
};

// Outside what a working 30BA in water can report: a stuck bus, a wrong device, a broken die.
inline bool plausible(const Reading& r, uint32_t d1, uint32_t d2) {
  return d1 != 0 && d2 != 0 && r.temp > -1500 && r.temp < 6000 && r.pressure > 3000 && r.pressure < 310000;
}

}  // namespace ms5837
}  // namespace fw
}  // namespace microrov

#endif
