// Probe: echoes every UART byte back, received by interrupt into a ring buffer as a firmware
// would, so that bursts longer than the UART's own buffer survive.
#include <avr/interrupt.h>

#include "probe_common.hpp"

namespace {
volatile uint8_t ring[256];
volatile uint8_t head = 0;
uint8_t tail = 0;
}  // namespace

ISR(USART_RX_vect) {
  ring[head] = UDR0;
  head = static_cast<uint8_t>(head + 1);
}

int main() {
  probe::uart_init();
  UCSR0B |= static_cast<uint8_t>(1 << RXCIE0);
  sei();
  for (;;) {
    while (tail != head) {
      probe::uart_put(ring[tail]);
      tail = static_cast<uint8_t>(tail + 1);
    }
  }
}
