// EEPROM reads. Writes go a byte at a time from the main loop (main.cpp): a byte takes 3.3 ms,
// a whole image about 0.3 s, which the control loop and the watchdog cannot wait for.
#include <avr/eeprom.h>

#include "hal.hpp"

namespace microrov {
namespace fw {
namespace hal {

void eeprom_read(uint16_t addr, uint8_t* data, uint16_t n) {
  eeprom_read_block(data, reinterpret_cast<const void*>(addr), n);
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov
