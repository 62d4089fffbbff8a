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
// |u| in units -> 0..255: one float conversion, then |u| k / 256 with k = 256 * 255 / full
// scale rounded up (131 for 500, 218 for 300; the product stays within 16 bits).
uint8_t duty(float u, uint16_t full_scale, uint16_t k) {
  int16_t m = static_cast<int16_t>(u);
  if (m < 0) m = static_cast<int16_t>(-m);
  if (static_cast<uint16_t>(m) >= full_scale) return 255;
  return static_cast<uint8_t>((static_cast<uint16_t>(m) * k) >> 8);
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
  const uint8_t v = duty(u.vertical, 500, 131), l = duty(u.left, 300, 218), r = duty(u.right, 300, 218);
  OCR1A = v;
  OCR0A = l;
  OCR0B = r;
  TCCR1A = static_cast<uint8_t>(_BV(WGM10) | (v ? _BV(COM1A1) : 0));
  TCCR0A = static_cast<uint8_t>(_BV(WGM01) | _BV(WGM00) | (l ? _BV(COM0A1) : 0) | (r ? _BV(COM0B1) : 0));
  uint8_t pd = PORTD & static_cast<uint8_t>(~(_BV(PD4) | _BV(PD7)));
  if (!(u.left < 0.0f)) pd |= _BV(PD7);
  if (!(u.right < 0.0f)) pd |= _BV(PD4);
  PORTD = pd;
  if (!(u.vertical < 0.0f)) PORTB |= _BV(PB0); else PORTB &= static_cast<uint8_t>(~_BV(PB0));
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov
