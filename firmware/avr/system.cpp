// Reset cause, watchdog, the step marker and delays.
//
// MCUSR is read and cleared in .init3, before the C runtime and main: after a watchdog reset
// the watchdog stays on (at its shortest timeout) and would reset the part again during start-up
// unless it is switched off first. The watchdog then runs at 120 ms, petted once per main-loop
// pass: a loop that stalls for longer resets the vehicle, which restarts disarmed.
#include <avr/io.h>
#include <avr/wdt.h>
#include <util/delay.h>

#include "hal.hpp"

namespace {
uint8_t mcusr_at_reset __attribute__((section(".noinit")));
}

extern "C" void microrov_save_reset_cause() __attribute__((naked, used, section(".init3")));
extern "C" void microrov_save_reset_cause() {
  mcusr_at_reset = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

namespace microrov {
namespace fw {
namespace hal {

uint8_t reset_cause() { return mcusr_at_reset; }
void watchdog_enable() { wdt_enable(WDTO_120MS); }
void watchdog_pet() { wdt_reset(); }

// GPIOR0 = 1 during the control step, 0 otherwise: the emulator counts the cycles between the
// two writes (a register no peripheral uses, one cycle to write).
void marker_init() { GPIOR0 = 0; }
void marker(bool on) { GPIOR0 = on ? 1 : 0; }

void delay_ms(uint16_t ms) {
  while (ms--) {
    _delay_ms(1);
    wdt_reset();
  }
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov
