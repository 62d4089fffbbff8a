// Three H-bridge channels: magnitude as PWM duty, sign on a direction pin (HIGH = command >= 0:
// vertical pushes down, left/right push forward).
//   vertical: OC1A (PB1), Timer1 8-bit fast PWM (mode 5, not mode 14: TOP fixed at 0xFF, ICR1
//             free), direction PB0; full duty = 500 units (VERT_MAX's ceiling).
//   left:     OC0A (PD6), Timer0 fast PWM (mode 3), direction PD7; full duty = 300 units.
//   right:    OC0B (PD5), Timer0 fast PWM (mode 3), direction PD4; full duty = 300 units.
// Both timers at F_CPU / 64 / 256 = 976.6 Hz. A zero command disconnects the compare output and
// holds the pin low: fast PWM at OCR = 0 still emits a one-count pulse every period.
#include <avr/io.h>

#include "hal.hpp"

namespace microrov {
namespace fw {
namespace hal {
namespace {
// |u| in units -> 0..255, rounded to the nearest count: truncating would take up to a count
// (1.2 units on a rear thruster) off every command, a gain loss the small commands of a settled
// loop feel most.
uint8_t duty(float u, float counts_per_unit) {
  const float c = __builtin_fabsf(u) * counts_per_unit + 0.5f;
  return c >= 255.0f ? 255 : static_cast<uint8_t>(c);
}
}  // namespace

void pwm_init() {
  DDRD |= _BV(PD4) | _BV(PD5) | _BV(PD6) | _BV(PD7);
  DDRB |= _BV(PB0) | _BV(PB1);
  PORTD &= static_cast<uint8_t>(~(_BV(PD4) | _BV(PD5) | _BV(PD6) | _BV(PD7)));
  PORTB &= static_cast<uint8_t>(~(_BV(PB0) | _BV(PB1)));
  TCCR0A = _BV(WGM01) | _BV(WGM00);  // compare outputs connected per channel in pwm_write
  TCCR0B = _BV(CS01) | _BV(CS00);    // /64
  TCCR1A = _BV(WGM10);
  TCCR1B = _BV(WGM12) | _BV(CS11) | _BV(CS10);  // mode 5, /64
  OCR0A = OCR0B = 0;
  OCR1A = 0;
}

void pwm_write(const control::ThrusterCommands<float>& u) {
  const uint8_t v = duty(u.vertical, 255.0f / 500.0f), l = duty(u.left, 255.0f / 300.0f), r = duty(u.right, 255.0f / 300.0f);
  OCR1A = v;
  OCR0A = l;
  OCR0B = r;
  TCCR1A = static_cast<uint8_t>(_BV(WGM10) | (v ? _BV(COM1A1) : 0));
  TCCR0A = static_cast<uint8_t>(_BV(WGM01) | _BV(WGM00) | (l ? _BV(COM0A1) : 0) | (r ? _BV(COM0B1) : 0));
  uint8_t pd = PORTD & static_cast<uint8_t>(~(_BV(PD4) | _BV(PD7)));
  if (!__builtin_signbit(u.left)) pd |= _BV(PD7);  // the sign bit: no float compare
  if (!__builtin_signbit(u.right)) pd |= _BV(PD4);
  PORTD = pd;
  if (!__builtin_signbit(u.vertical)) PORTB |= _BV(PB0); else PORTB &= static_cast<uint8_t>(~_BV(PB0));
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov
