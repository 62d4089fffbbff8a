#include "microrov/fil/thruster_outputs.hpp"

#include <sim_avr.h>
#include <avr_ioport.h>
#include <sim_irq.h>

namespace microrov::fil {

namespace {

using PinHook = ThrusterOutputs::PinHook;

void pin_changed(avr_irq_t*, std::uint32_t value, void* param) {
  auto* h = static_cast<PinHook*>(param);
  h->self->set_pin(h->index, value != 0);
}

// Duty at a compare-output pin with an 8-bit TOP (fast PWM mode 3/5 or phase-correct 1), or the
// plain port level when the compare output is disconnected.
Channel channel(const Emulator& e, std::uint8_t com, bool timer_8bit_pwm, bool clocked, std::uint16_t ocr,
                std::uint16_t ddr, std::uint8_t pwm_bit, std::uint16_t port, bool dir) {
  Channel c;
  c.forward = dir;
  if ((e.data(ddr) & (1u << pwm_bit)) == 0) return c;  // not an output: the bridge sees no drive
  if (com == 0) {
    c.duty = (e.data(port) & (1u << pwm_bit)) ? 1.0 : 0.0;
    return c;
  }
  if (!timer_8bit_pwm) {
    c.pwm_ok = false;
    return c;
  }
  if (!clocked) return c;
  const double d = (ocr > 255 ? 255 : ocr) / 255.0;
  if (com == 2) c.duty = d;
  else if (com == 3) c.duty = 1.0 - d;
  else c.pwm_ok = false;  // toggle mode: not a PWM drive
  return c;
}

}  // namespace

ThrusterOutputs::ThrusterOutputs(Emulator& emu, double vertical_max_command, double rear_max_command)
    : emu_(emu),
      vertical_max_(vertical_max_command),
      rear_max_(rear_max_command),
      hooks_{{this, 0}, {this, 1}, {this, 2}, {this, 3}, {this, 4}, {this, 5}} {
  avr_t* avr = emu.avr();
  irqs_[0] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 0);  // PB0
  irqs_[1] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('D'), 7);  // PD7
  irqs_[2] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('D'), 4);  // PD4
  irqs_[3] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 1);  // PB1
  irqs_[4] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('D'), 6);  // PD6
  irqs_[5] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('D'), 5);  // PD5
  for (int i = 0; i < 6; ++i) avr_irq_register_notify(irqs_[i], &pin_changed, &hooks_[i]);
}

ThrusterOutputs::~ThrusterOutputs() {
  for (int i = 0; i < 6; ++i) avr_irq_unregister_notify(irqs_[i], &pin_changed, &hooks_[i]);
}

void ThrusterOutputs::set_pin(int index, bool level) {
  const bool was = pins_[index];
  pins_[index] = level;
  if (index < 3 || level == was) return;
  const int k = index - 3;
  const std::uint64_t now = emu_.avr()->cycle;
  const double us_per_cycle = 1e6 / static_cast<double>(cpu_hz);
  if (level) {
    if (rise_[k] != 0) pulses_[k].period_us = static_cast<double>(now - rise_[k]) * us_per_cycle;
    rise_[k] = now;
  } else if (rise_[k] != 0) {
    pulses_[k].width_us = static_cast<double>(now - rise_[k]) * us_per_cycle;
    ++pulses_[k].count;
  }
}

OutputState ThrusterOutputs::state() const {
  const Emulator& e = emu_;
  OutputState s;
  const std::uint8_t t1a = e.data(reg::tccr1a), t1b = e.data(reg::tccr1b);
  const unsigned wgm1 = (t1a & 3u) | ((t1b >> 1) & 0xCu);
  const std::uint16_t ocr1a = static_cast<std::uint16_t>(e.data(reg::ocr1al) | (e.data(reg::ocr1ah) << 8));
  s.vertical = channel(e, static_cast<std::uint8_t>((t1a >> 6) & 3u), wgm1 == 5 || wgm1 == 1, (t1b & 7u) != 0, ocr1a,
                       reg::ddrb, 1, reg::portb, pins_[0]);
  const std::uint8_t t0a = e.data(reg::tccr0a), t0b = e.data(reg::tccr0b);
  const unsigned wgm0 = (t0a & 3u) | ((t0b >> 1) & 4u);
  const bool pwm0 = wgm0 == 3 || wgm0 == 1;
  const bool clk0 = (t0b & 7u) != 0;
  s.left = channel(e, static_cast<std::uint8_t>((t0a >> 6) & 3u), pwm0, clk0, e.data(reg::ocr0a), reg::ddrd, 6,
                   reg::portd, pins_[1]);
  s.right = channel(e, static_cast<std::uint8_t>((t0a >> 4) & 3u), pwm0, clk0, e.data(reg::ocr0b), reg::ddrd, 5,
                    reg::portd, pins_[2]);
  return s;
}

vehicle::Commands ThrusterOutputs::commands() const {
  const OutputState s = state();
  auto cmd = [](const Channel& c, double max) { return c.duty == 0.0 ? 0.0 : (c.forward ? 1.0 : -1.0) * c.duty * max; };
  return {cmd(s.vertical, vertical_max_), cmd(s.left, rear_max_), cmd(s.right, rear_max_)};
}

}  // namespace microrov::fil
