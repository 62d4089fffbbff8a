// Probe: a 1 kHz Timer2 tick as the contract's scheduler, and every 20 ms a "control step" of
// exactly 3000 cycles bracketed by GPIOR0 = 1 / 0; sleeps in between.
#include <avr/interrupt.h>
#include <avr/sleep.h>

#include "probe_common.hpp"

namespace {
volatile uint8_t ms = 0;
}

ISR(TIMER2_COMPA_vect) { ms = static_cast<uint8_t>(ms + 1); }

int main() {
  TCCR2A = static_cast<uint8_t>(1 << WGM21);
  TCCR2B = static_cast<uint8_t>((1 << CS22) | (1 << CS20));  // clk/128
  OCR2A = 124;
  TIMSK2 = static_cast<uint8_t>(1 << OCIE2A);
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();
  uint8_t last = 0;
  for (;;) {
    if (static_cast<uint8_t>(ms - last) >= 20) {
      last = static_cast<uint8_t>(last + 20);
      cli();
      GPIOR0 = 1;
      __builtin_avr_delay_cycles(3000);
      GPIOR0 = 0;
      sei();
    }
    sleep_mode();
  }
}
