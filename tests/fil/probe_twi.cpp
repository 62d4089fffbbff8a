// Probe: reads the MS5837 PROM and D1/D2 and the MPU-6050 over TWI, as the firmware would, and
// sends what it read on the UART as one 34-byte report (A5 5A, then big-endian fields) per loop.
#include <util/delay.h>

#include "probe_common.hpp"

namespace {

constexpr uint8_t ms5837_w = 0x76 << 1, ms5837_r = (0x76 << 1) | 1;
constexpr uint8_t mpu_w = 0x68 << 1, mpu_r = (0x68 << 1) | 1;

void ms_command(uint8_t c) {
  probe::twi_start(ms5837_w);
  probe::twi_write(c);
  probe::twi_stop();
}

// Reads n bytes after a STOP and a fresh START (the MS5837 protocol).
void ms_read(uint8_t* out, uint8_t n) {
  probe::twi_start(ms5837_r);
  for (uint8_t i = 0; i < n; ++i) out[i] = probe::twi_read(i + 1 < n);
  probe::twi_stop();
}

void mpu_write(uint8_t reg, uint8_t v) {
  probe::twi_start(mpu_w);
  probe::twi_write(reg);
  probe::twi_write(v);
  probe::twi_stop();
}

// Register pointer, repeated START, burst read (the MPU-6050 protocol).
void mpu_read(uint8_t reg, uint8_t* out, uint8_t n) {
  probe::twi_start(mpu_w);
  probe::twi_write(reg);
  probe::twi_start(mpu_r);
  for (uint8_t i = 0; i < n; ++i) out[i] = probe::twi_read(i + 1 < n);
  probe::twi_stop();
}

}  // namespace

int main() {
  probe::uart_init();
  probe::twi_init();
  ms_command(0x1E);
  _delay_ms(3);
  mpu_write(0x6B, 0x01);
  mpu_write(0x1B, 0x00);
  for (;;) {
    uint8_t r[34];
    r[0] = 0xA5;
    r[1] = 0x5A;
    for (uint8_t i = 0; i < 7; ++i) {
      ms_command(static_cast<uint8_t>(0xA0 + 2 * i));
      ms_read(r + 2 + 2 * i, 2);
    }
    ms_command(0x44);
    ms_command(0x00);
    ms_read(r + 16, 3);  // before the conversion is done: 0
    _delay_ms(3);
    ms_command(0x00);
    ms_read(r + 19, 3);  // D1
    ms_command(0x00);
    ms_read(r + 22, 3);  // read twice: 0
    ms_command(0x54);
    _delay_ms(3);
    ms_command(0x00);
    ms_read(r + 25, 3);  // D2
    mpu_read(0x75, r + 28, 1);
    mpu_read(0x47, r + 29, 2);
    r[31] = probe::twi_start(0x50 << 1) ? 1 : 0;  // nobody at 0x50: NACK
    probe::twi_stop();
    r[32] = 0;
    r[33] = 0x0D;
    for (uint8_t i = 0; i < sizeof r; ++i) probe::uart_put(r[i]);
    _delay_ms(2);
  }
}
