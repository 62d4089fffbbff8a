// The vehicle's UART0 as an in-process byte pipe. Bytes sent to the vehicle are paced at the
// line rate the firmware programmed (UBRR0, U2X0; 10 bits a byte) and held back while the
// emulated UART signals XOFF (its receive FIFO is full) or its receiver is disabled, so nothing
// is dropped. Bytes the firmware transmits are collected for receive().
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "microrov/fil/emulator.hpp"

struct avr_irq_t;

namespace microrov::fil {

class UartBridge {
 public:
  explicit UartBridge(Emulator& emu);
  ~UartBridge();
  UartBridge(const UartBridge&) = delete;
  UartBridge& operator=(const UartBridge&) = delete;

  void send(const std::uint8_t* data, std::size_t n);
  void send(const std::vector<std::uint8_t>& bytes) { send(bytes.data(), bytes.size()); }
  // Everything the firmware sent since the last call.
  std::vector<std::uint8_t> receive();

  std::size_t pending() const { return tx_.size(); }  // queued for the vehicle
  std::uint64_t bytes_to_vehicle() const { return delivered_; }
  std::uint64_t bytes_from_vehicle() const { return received_; }
  // Emulated cycles per byte at the firmware's current baud rate.
  std::uint64_t cycles_per_byte() const;

  // For the IRQ hooks and the pacing timer.
  void on_output(std::uint8_t byte);
  void on_xon() { xoff_ = false; }
  void on_xoff() { xoff_ = true; }
  std::uint64_t on_timer(std::uint64_t when);

 private:
  void arm();

  Emulator& emu_;
  avr_irq_t* in_ = nullptr;
  avr_irq_t* out_ = nullptr;
  avr_irq_t* xon_ = nullptr;
  avr_irq_t* xoff_irq_ = nullptr;
  std::deque<std::uint8_t> tx_;
  std::vector<std::uint8_t> rx_;
  bool xoff_ = false;
  bool armed_ = false;
  std::uint64_t delivered_ = 0, received_ = 0;
};

}  // namespace microrov::fil
