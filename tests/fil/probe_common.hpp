// Bare-metal helpers shared by the probe firmwares (AVR side): polled UART at the contract's
// 115200 baud (U2X, UBRR 16) and a polled TWI master at 400 kHz.
#pragma once

#include <avr/io.h>
#include <stdint.h>

namespace probe {

inline void uart_init() {
  UBRR0H = 0;
  UBRR0L = 16;
  UCSR0A = static_cast<uint8_t>(1 << U2X0);
  UCSR0B = static_cast<uint8_t>((1 << RXEN0) | (1 << TXEN0));
  UCSR0C = static_cast<uint8_t>((1 << UCSZ01) | (1 << UCSZ00));
}

inline void uart_put(uint8_t b) {
  while (!(UCSR0A & (1 << UDRE0))) {
  }
  UDR0 = b;
}

inline bool uart_ready() { return (UCSR0A & (1 << RXC0)) != 0; }

inline uint8_t uart_get() {
  while (!uart_ready()) {
  }
  return UDR0;
}

inline void twi_init() {
  TWSR = 0;
  TWBR = 12;
  TWCR = static_cast<uint8_t>(1 << TWEN);
}

inline void twi_wait() {
  while (!(TWCR & (1 << TWINT))) {
  }
}

// START (or repeated START) and the address byte; true when the slave acknowledged.
inline bool twi_start(uint8_t address_rw) {
  TWCR = static_cast<uint8_t>((1 << TWINT) | (1 << TWSTA) | (1 << TWEN));
  twi_wait();
  TWDR = address_rw;
  TWCR = static_cast<uint8_t>((1 << TWINT) | (1 << TWEN));
  twi_wait();
  const uint8_t s = TWSR & 0xF8;
  return s == 0x18 || s == 0x40;
}

inline bool twi_write(uint8_t b) {
  TWDR = b;
  TWCR = static_cast<uint8_t>((1 << TWINT) | (1 << TWEN));
  twi_wait();
  return (TWSR & 0xF8) == 0x28;
}

inline uint8_t twi_read(bool ack) {
  TWCR = static_cast<uint8_t>((1 << TWINT) | (1 << TWEN) | (ack ? (1 << TWEA) : 0));
  twi_wait();
  return TWDR;
}

inline void twi_stop() { TWCR = static_cast<uint8_t>((1 << TWINT) | (1 << TWEN) | (1 << TWSTO)); }

}  // namespace probe
