// Timer2 in CTC mode (OCR2A = 124, /128): a 1 ms interrupt that keeps the clock and raises the
// control tick every period_ms. Timer2 because Timer0 and Timer1 drive the thrusters.
#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "hal.hpp"

namespace microrov {
namespace fw {
namespace hal {
namespace {
volatile uint32_t ms;
volatile uint16_t period = 20;
volatile uint16_t count;
volatile uint8_t due;
}  // namespace

void tick_init(uint16_t period_ms) {
  period = period_ms;
  TCCR2A = _BV(WGM21);
  TCCR2B = _BV(CS22) | _BV(CS20);  // /128: 125 kHz
  OCR2A = 124;
  TIMSK2 = _BV(OCIE2A);
}

uint32_t millis() {
  uint32_t t;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { t = ms; }
  return t;
}

void tick_period(uint16_t period_ms) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { period = period_ms; }
}

bool tick_due() {
  if (!due) return false;
  due = 0;
  return true;
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov

using namespace microrov::fw::hal;

ISR(TIMER2_COMPA_vect) {
  ++ms;
  if (++count >= period) {
    count = 0;
    due = 1;
  }
}
