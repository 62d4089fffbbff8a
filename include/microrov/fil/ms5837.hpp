// The MS5837-30BA pressure sensor at 0x76: RESET, PROM read (7 words, CRC-4 in word 0 as in
// AN520), D1/D2 conversions with the datasheet's conversion times and ADC read (0 when no
// conversion has completed, and on a repeated read). Conversions return the codes that the
// datasheet's first- and second-order compensation turns back into the pressure and temperature
// set by the harness.
#pragma once

#include <array>
#include <cstdint>

#include "microrov/fil/i2c_slave.hpp"

namespace microrov::fil {

using Ms5837Prom = std::array<std::uint16_t, 7>;

// The datasheet's compensation: pressure in 0.1 mbar (the 30BA's unit) and temperature in
// 0.01 degC, second order included.
struct Ms5837Reading {
  std::int32_t pressure_decimbar = 0;
  std::int32_t temperature_centideg = 0;
};
Ms5837Reading ms5837_compensate(const Ms5837Prom& prom, std::uint32_t d1, std::uint32_t d2);

// CRC-4 over the PROM (word 0's top nibble excluded), as AN520 / the MS5837 datasheet.
std::uint8_t ms5837_crc4(const Ms5837Prom& prom);

// Typical calibration words C1..C6 with word 0's CRC filled in.
Ms5837Prom ms5837_default_prom();

// The raw codes whose compensation gives the nearest representable values to these conditions.
struct Ms5837Codes {
  std::uint32_t d1 = 0, d2 = 0;
};
Ms5837Codes ms5837_codes(const Ms5837Prom& prom, double pressure_mbar, double temperature_c);

class Ms5837 : public I2cSlave {
 public:
  explicit Ms5837(Emulator& emu, const Ms5837Prom& prom = ms5837_default_prom());

  // Conditions sampled when a conversion starts.
  void set_conditions(double pressure_mbar, double temperature_c);
  const Ms5837Prom& prom() const { return prom_; }
  std::uint64_t conversions() const { return conversions_; }

 protected:
  void on_start(bool read) override;
  void on_write(std::uint8_t byte) override;
  std::uint8_t on_read() override;
  void on_stop() override;

 private:
  Ms5837Prom prom_;
  double pressure_mbar_ = 1013.25, temperature_c_ = 20.0;
  bool command_pending_ = true;  // first byte written after START+W is a command
  std::uint32_t adc_ = 0;        // result of the conversion in progress or done
  std::uint64_t ready_cycle_ = 0;
  bool adc_valid_ = false;
  std::uint8_t out_[3] = {0, 0, 0};
  std::uint8_t out_len_ = 0, out_pos_ = 0;
  std::uint64_t conversions_ = 0;
};

}  // namespace microrov::fil
