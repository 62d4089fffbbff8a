// The three H-bridge channels as the contract wires them, decoded from the timers' registers
// and the direction pins into thruster commands: |command| = duty / 255 * max_command, sign from
// the direction pin (HIGH: >= 0). A channel whose compare output is not connected to its pin
// drives the pin's PORT level (0 or full); a pin not configured as output gives no drive.
#pragma once

#include <cstdint>

#include "microrov/fil/emulator.hpp"
#include "microrov/vehicle/dynamics.hpp"

struct avr_irq_t;

namespace microrov::fil {

struct Channel {
  double duty = 0.0;      // 0..1 at the PWM pin
  bool forward = false;   // direction pin level
  bool pwm_ok = true;     // false: the timer is in a mode the contract does not use
};

struct OutputState {
  Channel vertical, left, right;
};

class ThrusterOutputs {
 public:
  ThrusterOutputs(Emulator& emu, double vertical_max_command, double rear_max_command);
  ~ThrusterOutputs();
  ThrusterOutputs(const ThrusterOutputs&) = delete;
  ThrusterOutputs& operator=(const ThrusterOutputs&) = delete;

  OutputState state() const;
  vehicle::Commands commands() const;

  // Direction pin levels as seen through the I/O port IRQs (index 0 vertical, 1 left, 2 right).
  void set_pin(int index, bool level) { pins_[index] = level; }
  struct PinHook {
    ThrusterOutputs* self;
    int index;
  };

 private:
  Emulator& emu_;
  double vertical_max_, rear_max_;
  bool pins_[3] = {false, false, false};
  avr_irq_t* irqs_[3] = {nullptr, nullptr, nullptr};
  PinHook hooks_[3];
};

}  // namespace microrov::fil
