// MS5837-30BA: PROM CRC-4 and compensation against the numbers in the documents.
//
// Worked example: TE Connectivity MS5837-30BA datasheet, "Pressure and temperature calculation"
// (flow chart, typical values column): C1..C6 = 34982, 36352, 20328, 22354, 26646, 26146,
// D1 = 4958179, D2 = 6815414 -> dT = -5962, TEMP = 1981 (19.81 degC), SENS = 1145816755,
// P = 39998 (3999.8 mbar). The sheet prints OFF = 2381326464; C2 2^16 + C4 dT / 2^7 is
// 2381323464 (a digit slip in the sheet: P = 39998 follows from the latter).
// CRC-4: application note AN520's example words 0x3132 ... 0x4500 give 0xB.
#include "logic/ms5837.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

namespace ms = microrov::fw::ms5837;

namespace {
const uint16_t datasheet_prom[7] = {0, 34982, 36352, 20328, 22354, 26646, 26146};
constexpr uint32_t d1 = 4958179, d2 = 6815414;

void with_crc(uint16_t (&prom)[7]) {
  prom[0] = static_cast<uint16_t>((prom[0] & 0x0FFF) | (ms::crc4(prom) << 12));
}
}  // namespace

TEST(Ms5837, An520ExampleCrc) {
  const uint16_t words[8] = {0x3132, 0x3334, 0x3536, 0x3738, 0x3940, 0x4142, 0x4344, 0x4500};
  EXPECT_EQ(ms::crc4_words(words), 0xB);
}

TEST(Ms5837, PromCrcAcceptsTheRightNibbleAndCatchesEveryBitFlip) {
  uint16_t prom[7];
  for (int i = 0; i < 7; ++i) prom[i] = datasheet_prom[i];
  prom[0] = 0x0A5C;  // factory bits
  with_crc(prom);
  ASSERT_TRUE(ms::prom_ok(prom));
  for (int w = 0; w < 7; ++w)
    for (int b = 0; b < 16; ++b) {
      uint16_t bad[7];
      for (int i = 0; i < 7; ++i) bad[i] = prom[i];
      bad[w] = static_cast<uint16_t>(bad[w] ^ (1u << b));
      EXPECT_FALSE(ms::prom_ok(bad)) << "word " << w << " bit " << b;
    }
}

TEST(Ms5837, DatasheetExampleFirstOrder) {
  const ms::Reading r = ms::compensate_exact(datasheet_prom, d1, d2, false);
  EXPECT_EQ(r.temp, 1981);
  EXPECT_EQ(r.pressure, 39998);
}

TEST(Ms5837, DatasheetExampleSecondOrder) {
  // TEMP < 20 degC: Ti = 3 dT^2 / 2^33 = 0, OFFi = 3 (TEMP - 2000)^2 / 2 = 541,
  // SENSi = 5 (TEMP - 2000)^2 / 8 = 225: too small to move P by a count here.
  const ms::Reading r = ms::compensate_exact(datasheet_prom, d1, d2);
  EXPECT_EQ(r.temp, 1981);
  EXPECT_EQ(r.pressure, 39998);
}

TEST(Ms5837, SecondOrderMattersWhenCold) {
  // D2 for about 2 degC: the second-order terms are several counts.
  const uint32_t cold = 6815414 - 500000;
  const ms::Reading one = ms::compensate_exact(datasheet_prom, d1, cold, false);
  const ms::Reading two = ms::compensate_exact(datasheet_prom, d1, cold);
  EXPECT_LT(one.temp, 500);
  EXPECT_NE(one.pressure, two.pressure);
  EXPECT_LE(two.temp, one.temp);
}

TEST(Ms5837, FloatCompensationWithinOneCountOfTheIntegerReference) {
  uint16_t prom[7];
  for (int i = 0; i < 7; ++i) prom[i] = datasheet_prom[i];
  ms::Calibration cal;
  cal.set(prom);
  const ms::Reading ex = cal.compensate(d1, d2);
  EXPECT_EQ(ex.temp, 1981);
  EXPECT_EQ(ex.pressure, 39998);
  std::mt19937 rng(5837);
  std::uniform_int_distribution<uint32_t> dd2(6815414 - 1200000, 6815414 + 1200000);  // about -20 .. 60 degC
  std::uniform_int_distribution<uint32_t> dd1(2000000, 16000000);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const uint32_t a = dd1(rng), b = dd2(rng);
    const ms::Reading ref = ms::compensate_exact(prom, a, b);
    if (!ms::plausible(ref, a, b)) continue;
    const ms::Reading f = cal.compensate(a, b);
    ASSERT_LE(std::abs(f.pressure - ref.pressure), 1) << a << " " << b;
    ASSERT_LE(std::abs(f.temp - ref.temp), 1) << a << " " << b;
    ++checked;
  }
  EXPECT_GT(checked, 5000);
}

TEST(Ms5837, ImplausibleValuesAreRecognised) {
  const ms::Reading ok = ms::compensate_exact(datasheet_prom, d1, d2);
  EXPECT_TRUE(ms::plausible(ok, d1, d2));
  EXPECT_FALSE(ms::plausible(ok, 0, d2));  // ADC read without a finished conversion
  EXPECT_FALSE(ms::plausible(ok, d1, 0));
  EXPECT_FALSE(ms::plausible(ms::Reading{1981, 100}, d1, d2));     // 10 mbar: no water, no air
  EXPECT_FALSE(ms::plausible(ms::Reading{1981, 400000}, d1, d2));  // 40 bar: beyond the 30BA
  EXPECT_FALSE(ms::plausible(ms::Reading{9000, 39998}, d1, d2));   // 90 degC
}
