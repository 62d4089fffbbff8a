// USART0 at 115200 baud (U2X, UBRR 16: +2.1 %, inside the 8N1 tolerance). Receive into a ring in
// the RX interrupt so no byte is lost while the loop reads sensors; transmit from a ring in the
// data-register-empty interrupt so telemetry costs the loop only the copy. A full transmit ring
// makes uart_write wait (bounded by the line rate), never drop a frame half-written.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "hal.hpp"

namespace microrov {
namespace fw {
namespace hal {
namespace {
constexpr uint8_t rx_size = 128;  // powers of two: the index masks are cheap; 11 ms at 115200 baud
constexpr uint8_t tx_size = 128;  // three telemetry frames
volatile uint8_t rx_buf[rx_size];
volatile uint8_t rx_head, rx_tail, rx_overruns;
volatile uint8_t tx_buf[tx_size];
volatile uint8_t tx_head, tx_tail;
}  // namespace

void uart_init() {
  UCSR0A = _BV(U2X0);
  UBRR0 = 16;
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

bool uart_read(uint8_t& byte) {
  if (rx_tail == rx_head) return false;
  byte = rx_buf[rx_tail];
  rx_tail = static_cast<uint8_t>((rx_tail + 1) & (rx_size - 1));
  return true;
}

void uart_write(const uint8_t* data, uint16_t n) {
  for (uint16_t i = 0; i < n; ++i) {
    const uint8_t next = static_cast<uint8_t>((tx_head + 1) & (tx_size - 1));
    while (next == tx_tail) {
    }
    tx_buf[tx_head] = data[i];
    tx_head = next;
    UCSR0B |= _BV(UDRIE0);
  }
}

uint8_t uart_rx_overruns() { return rx_overruns; }

}  // namespace hal
}  // namespace fw
}  // namespace microrov

using namespace microrov::fw::hal;

ISR(USART_RX_vect) {
  const uint8_t b = UDR0;
  const uint8_t next = static_cast<uint8_t>((rx_head + 1) & (rx_size - 1));
  if (next == rx_tail) {
    ++rx_overruns;
    return;
  }
  rx_buf[rx_head] = b;
  rx_head = next;
}

ISR(USART_UDRE_vect) {
  if (tx_tail == tx_head) {
    UCSR0B &= static_cast<uint8_t>(~_BV(UDRIE0));
    return;
  }
  UDR0 = tx_buf[tx_tail];
  tx_tail = static_cast<uint8_t>((tx_tail + 1) & (tx_size - 1));
}
