// ADC0 (PC0) against AVcc, clock F_CPU / 128 = 125 kHz (the 50..200 kHz the datasheet asks for
// 10-bit accuracy): a conversion is 13 ADC clocks, 104 us, polled; the wait is bounded so that a
// dead ADC cannot stall the loop (the watchdog would take it for a hang).
#include <avr/io.h>

#include "hal.hpp"

namespace microrov {
namespace fw {
namespace hal {

void adc_init() {
  ADMUX = _BV(REFS0);  // AVcc reference, channel 0
  ADCSRA = _BV(ADEN) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0);
  DIDR0 = _BV(ADC0D);  // no digital input buffer on the analog pin
}

uint16_t adc_read() {
  ADCSRA |= _BV(ADSC);
  for (uint16_t i = 0; (ADCSRA & _BV(ADSC)) && i < 2000; ++i) {
  }
  return ADC;
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov
