// CRC-16/MCRF4XX, the checksum of MAVLink ("X.25" in its sources): polynomial 0x1021 reflected,
// init 0xFFFF, no final XOR; check value 0x6F91 for "123456789". Freestanding C++14.
//
// The byte-wise form below is MAVLink's crc_accumulate: no table, so nothing lands in the AVR's
// RAM (a 512-byte table would be a quarter of it).
#ifndef MICROROV_LINK_CRC_HPP
#define MICROROV_LINK_CRC_HPP

#include <stddef.h>
#include <stdint.h>

namespace microrov {
namespace link {

constexpr uint16_t crc_init = 0xFFFF;

constexpr uint16_t crc_accumulate(uint8_t byte, uint16_t crc) {
  const uint8_t t0 = static_cast<uint8_t>(byte ^ static_cast<uint8_t>(crc & 0xFFu));
  const uint8_t t = static_cast<uint8_t>(t0 ^ static_cast<uint8_t>(t0 << 4));
  return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(t) << 8) ^ (static_cast<uint16_t>(t) << 3) ^
                               (t >> 4));
}

constexpr uint16_t crc_calculate(const uint8_t* data, size_t n, uint16_t crc = crc_init) {
  for (size_t i = 0; i < n; ++i) crc = crc_accumulate(data[i], crc);
  return crc;
}

}  // namespace link
}  // namespace microrov

#endif
