// An I2C slave chip on the emulated TWI bus (TwiBus): acknowledges its own 7-bit address and
// each byte written, and answers reads. Several slaves share the bus; the bus hands each
// transaction to the slave addressed.
#pragma once

#include <cstdint>

#include "microrov/fil/emulator.hpp"

namespace microrov::fil {

class I2cSlave {
 public:
  I2cSlave(Emulator& emu, std::uint8_t address7);
  virtual ~I2cSlave();
  I2cSlave(const I2cSlave&) = delete;
  I2cSlave& operator=(const I2cSlave&) = delete;

  std::uint8_t address() const { return address_; }
  // A fault for the firmware's tests: a chip that does not respond NACKs its address, as an
  // unpowered, unplugged or latched-up one would. On until switched off.
  void set_responding(bool on) { responding_ = on; }
  bool responding() const { return responding_; }
  // Transactions addressed to this chip (START or repeated START with its address).
  std::uint64_t transactions() const { return transactions_; }

  // Called by the bus: a START (or repeated START) with this chip's address, a byte written by
  // the master, a byte read by it, a STOP.
  void start(bool read) {
    ++transactions_;
    on_start(read);
  }
  void write(std::uint8_t byte) { on_write(byte); }
  std::uint8_t read() { return on_read(); }
  void stop() { on_stop(); }

 protected:
  virtual void on_start(bool read) = 0;
  virtual void on_write(std::uint8_t byte) = 0;
  virtual std::uint8_t on_read() = 0;
  virtual void on_stop() {}
  Emulator& emulator() { return emu_; }

 private:
  Emulator& emu_;
  std::uint8_t address_;
  std::uint64_t transactions_ = 0;
  bool responding_ = true;
};

}  // namespace microrov::fil
