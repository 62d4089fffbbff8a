// A voltage on one of the emulated ATmega328P's ADC pins (simavr's ADC converts it against
// AVcc = 5 V when the firmware samples): the turbidity sensor's output on ADC0.
#pragma once

#include "microrov/fil/emulator.hpp"

struct avr_irq_t;

namespace microrov::fil {

class AnalogInput {
 public:
  AnalogInput(Emulator& emu, int channel);
  void set_volts(double v);  // clipped to 0 .. 5 V, as the pin would be
  double volts() const { return volts_; }

 private:
  avr_irq_t* irq_ = nullptr;
  double volts_ = 0.0;
};

}  // namespace microrov::fil
