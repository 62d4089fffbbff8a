// I2C (TWI) master, polled. Each wait for TWINT is bounded (about 1 ms, some 40 bus bytes at
// 400 kHz), so a missing or hung device costs a bounded time and a `false`, never a hang. After
// a failure the peripheral is switched off and on to release the bus.
#include <avr/io.h>

#include "hal.hpp"

namespace microrov {
namespace fw {
namespace hal {
namespace {
constexpr uint8_t tw_start = 0x08, tw_rep_start = 0x10, tw_mt_sla_ack = 0x18, tw_mt_data_ack = 0x28,
                  tw_mr_sla_ack = 0x40, tw_mr_data_ack = 0x50, tw_mr_data_nack = 0x58;

bool wait() {
  for (uint16_t n = 0; n < 4000; ++n)  // ~4 cycles per turn at least: >= 1 ms at 16 MHz
    if (TWCR & _BV(TWINT)) return true;
  return false;
}
uint8_t status() { return TWSR & 0xF8; }

bool start(uint8_t addr_rw, bool repeated) {
  TWCR = _BV(TWINT) | _BV(TWSTA) | _BV(TWEN);
  if (!wait() || status() != (repeated ? tw_rep_start : tw_start)) return false;
  TWDR = addr_rw;
  TWCR = _BV(TWINT) | _BV(TWEN);
  return wait() && status() == ((addr_rw & 1) ? tw_mr_sla_ack : tw_mt_sla_ack);
}
bool send(uint8_t b) {
  TWDR = b;
  TWCR = _BV(TWINT) | _BV(TWEN);
  return wait() && status() == tw_mt_data_ack;
}
void stop() {
  TWCR = _BV(TWINT) | _BV(TWSTO) | _BV(TWEN);
  for (uint16_t n = 0; n < 4000 && (TWCR & _BV(TWSTO)); ++n) {
  }
}
bool fail() {
  stop();
  TWCR = 0;  // reset the peripheral: a lost arbitration or stuck bus is left behind
  twi_init();
  return false;
}
bool receive(uint8_t* data, uint8_t n) {
  for (uint8_t i = 0; i < n; ++i) {
    const bool last = i + 1 == n;
    TWCR = static_cast<uint8_t>(_BV(TWINT) | _BV(TWEN) | (last ? 0 : _BV(TWEA)));
    if (!wait() || status() != (last ? tw_mr_data_nack : tw_mr_data_ack)) return false;
    data[i] = TWDR;
  }
  return true;
}
}  // namespace

void twi_init() {
  TWSR = 0;   // prescaler 1
  TWBR = 12;  // SCL = F_CPU / (16 + 2 TWBR) = 400 kHz
  TWCR = _BV(TWEN);
}

bool twi_write(uint8_t addr, const uint8_t* data, uint8_t n) {
  if (!start(static_cast<uint8_t>(addr << 1), false)) return fail();
  for (uint8_t i = 0; i < n; ++i)
    if (!send(data[i])) return fail();
  stop();
  return true;
}

bool twi_read(uint8_t addr, uint8_t* data, uint8_t n) {
  if (!start(static_cast<uint8_t>((addr << 1) | 1), false) || !receive(data, n)) return fail();
  stop();
  return true;
}

bool twi_write_reg(uint8_t addr, uint8_t reg, uint8_t value) {
  const uint8_t b[2] = {reg, value};
  return twi_write(addr, b, 2);
}

bool twi_read_regs(uint8_t addr, uint8_t reg, uint8_t* data, uint8_t n) {
  if (!start(static_cast<uint8_t>(addr << 1), false) || !send(reg)) return fail();
  if (!start(static_cast<uint8_t>((addr << 1) | 1), true) || !receive(data, n)) return fail();
  stop();
  return true;
}

}  // namespace hal
}  // namespace fw
}  // namespace microrov
