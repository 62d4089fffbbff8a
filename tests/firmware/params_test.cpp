// Parameter store: defaults, ranges, the EEPROM image and what a damaged image gives.
#include "logic/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace fw = microrov::fw;

namespace {
void id16(char (&out)[16], const char* s) { microrov::link::set_text(out, s); }
}  // namespace

TEST(Params, DefaultsAreInsideTheirRanges) {
  fw::ParamStore p;
  p.set_defaults();
  for (uint8_t i = 0; i < fw::param_count; ++i) {
    const fw::ParamInfo info = fw::param_info(i);
    EXPECT_TRUE(fw::ParamStore::valid(i, info.def)) << int(i);
    EXPECT_EQ(p[i], info.def);
  }
  EXPECT_FLOAT_EQ(p[fw::p_hv_kp], 400.0f);
  EXPECT_FLOAT_EQ(p[fw::p_yaw_kp], 270.0f);
}

TEST(Params, NamesRoundTripThroughFind) {
  for (uint8_t i = 0; i < fw::param_count; ++i) {
    char name[16];
    fw::param_name(i, name);
    EXPECT_GT(std::strlen(name), 0u);
    EXPECT_EQ(fw::ParamStore::find(name), i) << name;
  }
  char id[16];
  id16(id, "HV_KP");
  EXPECT_EQ(fw::ParamStore::find(id), fw::p_hv_kp);
  id16(id, "HV_K");
  EXPECT_EQ(fw::ParamStore::find(id), fw::param_count);
  id16(id, "HV_KPX");
  EXPECT_EQ(fw::ParamStore::find(id), fw::param_count);
}

TEST(Params, SetChecksRangeNaNAndWholeness) {
  fw::ParamStore p;
  p.set_defaults();
  EXPECT_EQ(p.set(fw::p_hv_kp, std::numeric_limits<float>::quiet_NaN()), fw::SetResult::rejected);
  EXPECT_EQ(p.set(fw::p_hv_kp, std::numeric_limits<float>::infinity()), fw::SetResult::rejected);
  EXPECT_EQ(p.set(fw::p_hv_kp, 2000.5f), fw::SetResult::rejected);
  EXPECT_EQ(p.set(fw::p_hv_kp, -1.0f), fw::SetResult::rejected);
  EXPECT_FLOAT_EQ(p[fw::p_hv_kp], 400.0f);
  EXPECT_EQ(p.set(fw::p_ctrl_rate_hz, 25.5f), fw::SetResult::rejected);  // integer parameter
  EXPECT_EQ(p.set(fw::p_hv_kp, 550.0f), fw::SetResult::accepted);
  EXPECT_FLOAT_EQ(p[fw::p_hv_kp], 550.0f);
  EXPECT_EQ(p.set(fw::param_count, 1.0f), fw::SetResult::unknown);
}

TEST(Params, ImageRoundTripsAndHasTheDocumentedLayout) {
  fw::ParamStore p;
  p.set_defaults();
  ASSERT_EQ(p.set(fw::p_yaw_ki, 70.0f), fw::SetResult::accepted);
  uint8_t img[fw::param_image_size];
  p.image(img);
  EXPECT_EQ(img[0], 0x4D);  // "MR" little-endian
  EXPECT_EQ(img[1], 0x52);
  EXPECT_EQ(img[2], fw::param_version);
  EXPECT_EQ(img[3], fw::param_count);
  float v;
  std::memcpy(&v, img + 4 + 4 * fw::p_yaw_ki, 4);
  EXPECT_EQ(v, 70.0f);
  const uint16_t crc = microrov::link::crc_calculate(img, fw::param_image_size - 2);
  EXPECT_EQ(img[fw::param_image_size - 2], crc & 0xFF);
  EXPECT_EQ(img[fw::param_image_size - 1], crc >> 8);
  fw::ParamStore q;
  EXPECT_TRUE(q.load(img));
  EXPECT_FALSE(q.defaulted());
  EXPECT_EQ(q[fw::p_yaw_ki], 70.0f);
}

TEST(Params, CorruptImageGivesDefaultsAndSaysSo) {
  fw::ParamStore p;
  p.set_defaults();
  ASSERT_EQ(p.set(fw::p_hv_kp, 600.0f), fw::SetResult::accepted);
  uint8_t good[fw::param_image_size];
  p.image(good);
  for (uint16_t k = 0; k < fw::param_image_size; ++k) {  // any one flipped byte
    uint8_t img[fw::param_image_size];
    std::memcpy(img, good, sizeof img);
    img[k] ^= 0x5A;
    fw::ParamStore q;
    EXPECT_FALSE(q.load(img)) << k;
    EXPECT_TRUE(q.defaulted());
    EXPECT_FLOAT_EQ(q[fw::p_hv_kp], 400.0f);
  }
  uint8_t blank[fw::param_image_size];
  std::memset(blank, 0xFF, sizeof blank);  // an erased EEPROM
  fw::ParamStore q;
  EXPECT_FALSE(q.load(blank));
  EXPECT_TRUE(q.defaulted());
}

TEST(Params, ImageWithValidCrcButValueOutOfRangeIsRefused) {
  fw::ParamStore p;
  p.set_defaults();
  uint8_t img[fw::param_image_size];
  p.image(img);
  const float bad = 1e6f;
  std::memcpy(img + 4 + 4 * fw::p_hv_kp, &bad, 4);
  const uint16_t crc = microrov::link::crc_calculate(img, fw::param_image_size - 2);
  img[fw::param_image_size - 2] = static_cast<uint8_t>(crc & 0xFF);
  img[fw::param_image_size - 1] = static_cast<uint8_t>(crc >> 8);
  fw::ParamStore q;
  EXPECT_FALSE(q.load(img));
  EXPECT_FLOAT_EQ(q[fw::p_hv_kp], 400.0f);
}
