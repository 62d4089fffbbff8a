// The three thruster outputs, in one of two modes (THR_MODE, logic/servo.hpp).
//
// H-bridges: magnitude as PWM duty, sign on a direction pin (HIGH = command >= 0: vertical
// pushes down, left/right push forward).
//   vertical: OC1A (PB1), Timer1 8-bit fast PWM (mode 5, not mode 14: TOP fixed at 0xFF, ICR1
//             free), direction PB0; full duty = 500 units (VERT_MAX's ceiling).
//   left:     OC0A (PD6), Timer0 fast PWM (mode 3), direction PD7; full duty = 300 units.
//   right:    OC0B (PD5), Timer0 fast PWM (mode 3), direction PD4; full duty = 300 units.
// Both timers at F_CPU / 64 / 256 = 976.6 Hz. A zero command disconnects the compare output and
// holds the pin low: fast PWM at OCR = 0 still emits a one-count pulse every period.
//
// Servo pulses (ESCs), on the same three pins, direction pins held low, Timer0 stopped: Timer1 in
// CTC (mode 4, TOP = OCR1A, /8: 0.5 us a count) times the period; its compare-A interrupt raises
// all three pins, and compare B, stepped through the three widths in ascending order, lowers
// each. Two timer compare outputs cannot serve three pins, so all three are driven by software
// in the interrupts, with the same latency at both edges. Widths within a few counts of each
// other are ended in one interrupt by waiting for the counter, not left to a match the counter
// may already have passed.
#include <avr/interrupt.h>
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

constexpr uint8_t pulse_b = _BV(PB1), pulse_d = _BV(PD5) | _BV(PD6);

// One period's pulse ends: counts from the period's start, ascending, and the pins they lower.
struct Schedule {
  uint16_t end[3];
  uint8_t b[3], d[3];
  uint8_t n;  // distinct ends: equal widths end in one write, with no skew between the pins
};
Schedule pending, current;  // pending: written by pwm_write, taken at the next period's start
volatile bool fresh;
uint8_t next_end = 3;
ServoConfig config;

void neutral_pins() {
  PORTD &= static_cast<uint8_t>(~(_BV(PD4) | _BV(PD5) | _BV(PD6) | _BV(PD7)));
  PORTB &= static_cast<uint8_t>(~(_BV(PB0) | _BV(PB1)));
}

void hbridge_init() {
  TIMSK1 = 0;
  neutral_pins();
  TCCR0A = _BV(WGM01) | _BV(WGM00);  // compare outputs connected per channel in pwm_write
  TCCR0B = _BV(CS01) | _BV(CS00);    // /64
  TCCR1A = _BV(WGM10);
  TCCR1B = _BV(WGM12) | _BV(CS11) | _BV(CS10);  // mode 5, /64
  OCR0A = OCR0B = 0;
  OCR1A = 0;
}

void hbridge_write(const control::ThrusterCommands<float>& u) {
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

// The compare-B interrupt reaches its port write this many counts later than compare A reaches
// its (its prologue saves more registers, then the loop): measured in the emulator, 3.1 us.
constexpr uint16_t end_latency = 6;

// The widths in counts, sorted; a pulse of w counts ends at count w - 1 (it starts at TOP),
// less the interrupts' latency difference.
void servo_schedule(uint16_t v, uint16_t l, uint16_t r) {
  Schedule s = {{static_cast<uint16_t>(v - 1 - end_latency), static_cast<uint16_t>(l - 1 - end_latency),
                 static_cast<uint16_t>(r - 1 - end_latency)},
                {_BV(PB1), 0, 0},
                {0, _BV(PD6), _BV(PD5)},
                3};
  for (uint8_t i = 1; i < 3; ++i)
    for (uint8_t k = i; k > 0 && s.end[k] < s.end[k - 1]; --k) {
      const uint16_t e = s.end[k];
      s.end[k] = s.end[k - 1];
      s.end[k - 1] = e;
      const uint8_t b = s.b[k], d = s.d[k];
      s.b[k] = s.b[k - 1];
      s.d[k] = s.d[k - 1];
      s.b[k - 1] = b;
      s.d[k - 1] = d;
    }
  s.n = 1;
  for (uint8_t i = 1; i < 3; ++i) {
    const uint8_t j = static_cast<uint8_t>(s.n - 1);
    if (s.end[i] == s.end[j]) {
      s.b[j] |= s.b[i];
      s.d[j] |= s.d[i];
    } else {
      s.end[s.n] = s.end[i];
      s.b[s.n] = s.b[i];
      s.d[s.n] = s.d[i];
      ++s.n;
    }
  }
  const uint8_t sreg = SREG;
  cli();
  pending = s;
  fresh = true;
  SREG = sreg;
}

void servo_init() {
  const uint16_t n = servo_neutral_us * servo_counts_per_us;
  const uint8_t sreg = SREG;
  cli();
  TIMSK1 = 0;
  TCCR0A = 0;
  TCCR0B = 0;
  neutral_pins();
  TCCR1A = 0;
  TCCR1B = _BV(WGM12) | _BV(CS11);  // CTC, TOP = OCR1A, /8
  OCR1A = static_cast<uint16_t>(config.period - 1);
  TCNT1 = 0;
  next_end = 3;
  SREG = sreg;
  servo_schedule(n, n, n);
  TIFR1 = _BV(OCF1A) | _BV(OCF1B);
  TIMSK1 = _BV(OCIE1A) | _BV(OCIE1B);
}
}  // namespace

void pwm_init() {
  DDRD |= _BV(PD4) | _BV(PD5) | _BV(PD6) | _BV(PD7);
  DDRB |= _BV(PB0) | _BV(PB1);
  hbridge_init();
}

void pwm_configure(const ServoConfig& c) {
  const bool restart = c.enabled != config.enabled || (c.enabled && c.period != config.period);
  config = c;
  if (!restart) return;
  if (c.enabled) servo_init();
  else hbridge_init();
}

void pwm_write(const control::ThrusterCommands<float>& u) {
  if (!config.enabled) return hbridge_write(u);
  servo_schedule(servo_counts(u.vertical, 500.0f, config.reverse & 1u, config),
                 servo_counts(u.left, 300.0f, config.reverse & 2u, config),
                 servo_counts(u.right, 300.0f, config.reverse & 4u, config));
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov

ISR(TIMER1_COMPA_vect) {
  using namespace microrov::fw::hal;
  PORTB |= pulse_b;  // first: the edge the widths are timed from
  PORTD |= pulse_d;
  if (fresh) {
    current = pending;
    fresh = false;
  }
  OCR1B = current.end[0];
  next_end = 0;
}

ISR(TIMER1_COMPB_vect) {
  using namespace microrov::fw::hal;
  uint8_t k = next_end;
  while (k < current.n) {
    const uint16_t e = current.end[k];
    if (e > TCNT1 + 8u) {  // far enough ahead: its own match ends it
      OCR1B = e;
      break;
    }
    while (TCNT1 < e) {
    }
    PORTB &= static_cast<uint8_t>(~current.b[k]);
    PORTD &= static_cast<uint8_t>(~current.d[k]);
    ++k;
  }
  next_end = k;
}
