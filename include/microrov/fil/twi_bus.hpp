// The ATmega328P's TWI in master mode and the I2C bus behind it. simavr 1.6's own TWI model
// reports wrong status codes to a master (0x28 after SLA+W instead of 0x18, a stale code after
// SLA+R), so firmware that checks TWSR as the datasheet says would see every transfer fail; this
// model takes over the TWI registers (TWBR, TWSR, TWAR, TWDR, TWCR, TWAMR) instead. Each START,
// address and data byte completes after its bus time at the programmed SCL rate, then sets
// TWINT (and raises TWI_vect when TWIE is set) with the datasheet's status code.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

struct avr_t;

namespace microrov::fil {

class I2cSlave;

class TwiBus {
 public:
  explicit TwiBus(avr_t* avr);
  ~TwiBus();
  TwiBus(const TwiBus&) = delete;
  TwiBus& operator=(const TwiBus&) = delete;

  void attach(I2cSlave* s);
  void detach(I2cSlave* s);
  void reset();  // MCU reset: the peripheral's reset state

  // Transfers that found no slave at their address (NACK), or one not responding.
  std::uint64_t nacks() const { return nacks_; }

  // A fault for the firmware's tests: a slave holding SDA low (a stuck bus). The bus is busy: a
  // START waits for it to be free and sets no TWINT; a byte in flight loses arbitration (status
  // 0x38) when sent, reads as 0x00 when received. Released, a START still waiting goes out.
  void set_sda_stuck_low(bool on);
  bool sda_stuck_low() const { return sda_low_; }

  // For the register hooks and the completion timer.
  void write_twcr(std::uint8_t v);
  void write_twsr(std::uint8_t v);
  void complete();

 private:
  enum class Phase { idle, started, transmit, receive, transmit_nack, receive_nack };
  void schedule(std::uint8_t status, std::uint64_t bit_times);
  std::uint64_t bit_cycles() const;
  void stop();

  avr_t* avr_;
  std::vector<I2cSlave*> slaves_;
  I2cSlave* target_ = nullptr;
  Phase phase_ = Phase::idle;
  std::uint8_t next_status_ = 0xF8;
  bool busy_ = false;
  bool sda_low_ = false;
  bool start_waiting_ = false;  // a START asked for while the bus was stuck
  std::uint64_t nacks_ = 0;
  struct Vector;
  std::unique_ptr<Vector> vector_;
};

}  // namespace microrov::fil
