// Probe: drives the thruster outputs as the contract says. Takes 4-byte packets on the UART
// (55, channel 0 vertical / 1 left / 2 right, duty, direction) and answers AA channel.
#include "probe_common.hpp"

int main() {
  probe::uart_init();
  DDRB |= static_cast<uint8_t>((1 << PB1) | (1 << PB0));
  DDRD |= static_cast<uint8_t>((1 << PD6) | (1 << PD5) | (1 << PD7) | (1 << PD4));
  // Timer1 fast PWM 8-bit (mode 5), non-inverting OC1A, clk/64.
  TCCR1A = static_cast<uint8_t>((1 << COM1A1) | (1 << WGM10));
  TCCR1B = static_cast<uint8_t>((1 << WGM12) | (1 << CS11) | (1 << CS10));
  OCR1A = 0;
  // Timer0 fast PWM (mode 3), non-inverting OC0A and OC0B, clk/64.
  TCCR0A = static_cast<uint8_t>((1 << COM0A1) | (1 << COM0B1) | (1 << WGM01) | (1 << WGM00));
  TCCR0B = static_cast<uint8_t>((1 << CS01) | (1 << CS00));
  OCR0A = 0;
  OCR0B = 0;
  for (;;) {
    if (probe::uart_get() != 0x55) continue;
    const uint8_t ch = probe::uart_get();
    const uint8_t duty = probe::uart_get();
    const uint8_t dir = probe::uart_get();
    if (ch == 0) {
      OCR1A = duty;
      if (dir) PORTB |= static_cast<uint8_t>(1 << PB0);
      else PORTB &= static_cast<uint8_t>(~(1 << PB0));
    } else if (ch == 1) {
      OCR0A = duty;
      if (dir) PORTD |= static_cast<uint8_t>(1 << PD7);
      else PORTD &= static_cast<uint8_t>(~(1 << PD7));
    } else if (ch == 2) {
      OCR0B = duty;
      if (dir) PORTD |= static_cast<uint8_t>(1 << PD4);
      else PORTD &= static_cast<uint8_t>(~(1 << PD4));
    }
    probe::uart_put(0xAA);
    probe::uart_put(ch);
  }
}
