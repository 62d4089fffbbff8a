// Constant tables that live in flash on the AVR (PROGMEM) and in ordinary memory on the host.
// The ATmega328P copies every initialised variable into its 2 KB of RAM at boot, so parameter
// names and status texts must stay in flash and be read byte by byte.
#ifndef MICROROV_FW_FLASH_HPP
#define MICROROV_FW_FLASH_HPP

#include <stddef.h>
#include <stdint.h>

#ifdef __AVR__
#include <avr/pgmspace.h>
#define FW_FLASH PROGMEM
#else
#define FW_FLASH
#endif

namespace microrov {
namespace fw {

inline uint8_t flash_byte(const void* p) {
#ifdef __AVR__
  return pgm_read_byte(p);
#else
  return *static_cast<const uint8_t*>(p);
#endif
}

// Copies n bytes of a flash object into RAM.
inline void flash_copy(void* dst, const void* src, size_t n) {
  uint8_t* d = static_cast<uint8_t*>(dst);
  const uint8_t* s = static_cast<const uint8_t*>(src);
  for (size_t i = 0; i < n; ++i) d[i] = flash_byte(s + i);
}

// The k-th string of a flash table of NUL-separated strings.
__attribute__((noinline)) inline const char* flash_nth(const char* table, uint8_t k) {
  while (k--)
    while (flash_byte(table++) != 0) {
    }
  return table;
}

}  // namespace fw
}  // namespace microrov

#endif
