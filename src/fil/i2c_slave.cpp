#include "microrov/fil/i2c_slave.hpp"

#include "microrov/fil/twi_bus.hpp"

namespace microrov::fil {

I2cSlave::I2cSlave(Emulator& emu, std::uint8_t address7) : emu_(emu), address_(address7) { emu.twi().attach(this); }

I2cSlave::~I2cSlave() { emu_.twi().detach(this); }

}  // namespace microrov::fil
