#include "microrov/fil/uart_bridge.hpp"

#include <sim_avr.h>
#include <avr_uart.h>
#include <sim_cycle_timers.h>
#include <sim_irq.h>
#include <sim_io.h>

namespace microrov::fil {

namespace {
void output_hook(avr_irq_t*, std::uint32_t v, void* p) { static_cast<UartBridge*>(p)->on_output(static_cast<std::uint8_t>(v)); }
void xon_hook(avr_irq_t*, std::uint32_t, void* p) { static_cast<UartBridge*>(p)->on_xon(); }
void xoff_hook(avr_irq_t*, std::uint32_t, void* p) { static_cast<UartBridge*>(p)->on_xoff(); }
avr_cycle_count_t timer_hook(avr_t*, avr_cycle_count_t when, void* p) { return static_cast<UartBridge*>(p)->on_timer(when); }
constexpr std::uint8_t rxen0 = 1 << 4;
}  // namespace

UartBridge::UartBridge(Emulator& emu) : emu_(emu) {
  avr_t* avr = emu.avr();
  in_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  out_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT);
  xon_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON);
  xoff_irq_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF);
  avr_irq_register_notify(out_, &output_hook, this);
  avr_irq_register_notify(xon_, &xon_hook, this);
  avr_irq_register_notify(xoff_irq_, &xoff_hook, this);
}

UartBridge::~UartBridge() {
  avr_irq_unregister_notify(out_, &output_hook, this);
  avr_irq_unregister_notify(xon_, &xon_hook, this);
  avr_irq_unregister_notify(xoff_irq_, &xoff_hook, this);
  if (armed_) avr_cycle_timer_cancel(emu_.avr(), &timer_hook, this);
}

std::uint64_t UartBridge::cycles_per_byte() const {
  const unsigned ubrr = emu_.data(reg::ubrr0l) | ((emu_.data(reg::ubrr0h) & 0x0Fu) << 8);
  const unsigned per_bit = ((emu_.data(reg::ucsr0a) & 0x02u) ? 8u : 16u) * (ubrr + 1u);
  return 10ull * per_bit;  // 8N1: start, 8 data, stop
}

void UartBridge::send(const std::uint8_t* data, std::size_t n) {
  tx_.insert(tx_.end(), data, data + n);
  arm();
}

void UartBridge::arm() {
  if (armed_ || tx_.empty()) return;
  armed_ = true;
  avr_cycle_timer_register(emu_.avr(), cycles_per_byte(), &timer_hook, this);
}

std::uint64_t UartBridge::on_timer(std::uint64_t when) {
  // Held back, not dropped, while the receiver is off or its FIFO is full.
  if (!tx_.empty() && !xoff_ && (emu_.data(reg::ucsr0b) & rxen0)) {
    const std::uint8_t b = tx_.front();
    tx_.pop_front();
    ++delivered_;
    avr_raise_irq(in_, b);
  }
  if (tx_.empty()) {
    armed_ = false;
    return 0;
  }
  return when + cycles_per_byte();
}

void UartBridge::on_output(std::uint8_t byte) {
  rx_.push_back(byte);
  ++received_;
}

std::vector<std::uint8_t> UartBridge::receive() {
  std::vector<std::uint8_t> out;
  out.swap(rx_);
  return out;
}

}  // namespace microrov::fil
