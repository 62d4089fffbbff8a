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

// The last complete pulse at a thruster's PWM pin (servo mode: an ESC's input), timed in
// emulated cycles from rising edge to falling edge and from one rising edge to the next.
struct Pulse {
  double width_us = 0.0;   // 0: no complete pulse yet
  double period_us = 0.0;  // 0: fewer than two rising edges yet
  std::uint64_t count = 0; // complete pulses seen
};

class ThrusterOutputs {
 public:
  ThrusterOutputs(Emulator& emu, double vertical_max_command, double rear_max_command);
  ~ThrusterOutputs();
  ThrusterOutputs(const ThrusterOutputs&) = delete;
  ThrusterOutputs& operator=(const ThrusterOutputs&) = delete;

  OutputState state() const;
  vehicle::Commands commands() const;
  // The pulses at the PWM pins (PB1, PD6, PD5), index 0 vertical, 1 left, 2 right.
  Pulse pulse(int index) const { return pulses_[index]; }

  // Pin levels as seen through the I/O port IRQs: index 0..2 the direction pins, 3..5 the PWM
  // pins (vertical, left, right).
  void set_pin(int index, bool level);
  struct PinHook {
    ThrusterOutputs* self;
    int index;
  };

 private:
  Emulator& emu_;
  double vertical_max_, rear_max_;
  bool pins_[6] = {};
  std::uint64_t rise_[3] = {};  // cycle of the last rising edge at each PWM pin
  Pulse pulses_[3];
  avr_irq_t* irqs_[6] = {};
  PinHook hooks_[6];
};

}  // namespace microrov::fil
