#include "microrov/fil/analog_input.hpp"

#include <simavr/avr_adc.h>
#include <simavr/sim_avr.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace microrov::fil {

AnalogInput::AnalogInput(Emulator& emu, int channel) {
  if (channel < 0 || channel > 7) throw std::invalid_argument("AnalogInput: the ATmega328P has ADC0..ADC7");
  avr_t* avr = emu.avr();
  // The ADC reads its reference from these (millivolts); simavr leaves them at 0.
  avr->vcc = avr->avcc = avr->aref = 5000;
  irq_ = avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, static_cast<uint32_t>(ADC_IRQ_ADC0 + channel));
  set_volts(0.0);
}

void AnalogInput::set_volts(double v) {
  volts_ = std::clamp(v, 0.0, 5.0);
  // simavr converts whole millivolts as floor(mV * 1023 / 5000); the chip's ideal transfer
  // rounds (its first step at half a count), so half a count goes in first: without it every
  // reading is half a count low on average (0.06 NTU of the turbidity sensor).
  constexpr double half_count_mv = 0.5 * 5000.0 / 1023.0;
  avr_raise_irq(irq_, static_cast<uint32_t>(std::lround(std::min(volts_ * 1000.0 + half_count_mv, 5000.0))));
}

}  // namespace microrov::fil
