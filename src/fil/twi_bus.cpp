#include "microrov/fil/twi_bus.hpp"

#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_interrupts.h>

#include <algorithm>

#include "microrov/fil/i2c_slave.hpp"

namespace microrov::fil {

namespace {

constexpr std::uint16_t twbr = 0xB8, twsr = 0xB9, twar = 0xBA, twdr = 0xBB, twcr = 0xBC, twamr = 0xBD;
constexpr std::uint8_t twint = 0x80, twea = 0x40, twsta = 0x20, twsto = 0x10, twen = 0x04, twie = 0x01;
constexpr std::uint8_t twi_vector = 24;  // TWI_vect on the ATmega328P

// Status codes (datasheet table 22-2, 22-3).
constexpr std::uint8_t st_start = 0x08, st_rep_start = 0x10, st_mt_sla_ack = 0x18, st_mt_sla_nack = 0x20,
                       st_mt_data_ack = 0x28, st_mt_data_nack = 0x30, st_mr_sla_ack = 0x40, st_mr_sla_nack = 0x48,
                       st_arbitration_lost = 0x38, st_mr_data_ack = 0x50, st_mr_data_nack = 0x58,
                       st_no_state = 0xF8;

void store(avr_t* avr, avr_io_addr_t addr, std::uint8_t v, void*) { avr->data[addr] = v; }
void twcr_hook(avr_t*, avr_io_addr_t, std::uint8_t v, void* p) { static_cast<TwiBus*>(p)->write_twcr(v); }
void twsr_hook(avr_t*, avr_io_addr_t, std::uint8_t v, void* p) { static_cast<TwiBus*>(p)->write_twsr(v); }
avr_cycle_count_t done_hook(avr_t*, avr_cycle_count_t, void* p) {
  static_cast<TwiBus*>(p)->complete();
  return 0;
}

void own_write(avr_t* avr, std::uint16_t addr, avr_io_write_t fn, void* param) {
  auto& io = avr->io[AVR_DATA_TO_IO(addr)];
  io.w.c = fn;
  io.w.param = param;
}
void own_plain_read(avr_t* avr, std::uint16_t addr) {
  auto& io = avr->io[AVR_DATA_TO_IO(addr)];
  io.r.c = nullptr;
  io.r.param = nullptr;
}

}  // namespace

struct TwiBus::Vector {
  avr_int_vector_t v{};
};

TwiBus::TwiBus(avr_t* avr) : avr_(avr), vector_(std::make_unique<Vector>()) {
  for (std::uint16_t a : {twbr, twar, twdr, twamr}) own_write(avr, a, &store, nullptr);
  own_write(avr, twcr, &twcr_hook, this);
  own_write(avr, twsr, &twsr_hook, this);
  for (std::uint16_t a : {twbr, twsr, twar, twdr, twcr, twamr}) own_plain_read(avr, a);
  avr_int_vector_t& v = vector_->v;
  v.vector = twi_vector;
  v.enable = avr_regbit_t{twcr, 0, 1};
  v.raised = avr_regbit_t{twcr, 7, 1};
  v.raise_sticky = 1;  // TWINT stays set while the ISR runs, until software writes it
  avr_register_vector(avr, &v);
  reset();
}

TwiBus::~TwiBus() {
  if (busy_) avr_cycle_timer_cancel(avr_, &done_hook, this);
}

void TwiBus::attach(I2cSlave* s) { slaves_.push_back(s); }

void TwiBus::detach(I2cSlave* s) {
  slaves_.erase(std::remove(slaves_.begin(), slaves_.end(), s), slaves_.end());
  if (target_ == s) target_ = nullptr;
}

void TwiBus::set_sda_stuck_low(bool on) {
  sda_low_ = on;
  if (on || !start_waiting_) return;
  start_waiting_ = false;
  if (!(avr_->data[twcr] & twen)) return;
  schedule(phase_ != Phase::idle ? st_rep_start : st_start, 1);
  phase_ = Phase::started;
}

void TwiBus::reset() {
  if (busy_) avr_cycle_timer_cancel(avr_, &done_hook, this);
  busy_ = false;
  start_waiting_ = false;
  if (target_) target_->stop();
  target_ = nullptr;
  phase_ = Phase::idle;
  avr_->data[twbr] = 0;
  avr_->data[twsr] = st_no_state;
  avr_->data[twar] = 0xFE;
  avr_->data[twdr] = 0xFF;
  avr_->data[twcr] = 0;
  avr_->data[twamr] = 0;
}

std::uint64_t TwiBus::bit_cycles() const {
  // SCL = F_CPU / (16 + 2 TWBR 4^TWPS)
  const unsigned ps = avr_->data[twsr] & 3u;
  return 16u + 2u * avr_->data[twbr] * (1u << (2 * ps));
}

void TwiBus::schedule(std::uint8_t status, std::uint64_t bit_times) {
  next_status_ = status;
  busy_ = true;
  avr_cycle_timer_register(avr_, bit_times * bit_cycles(), &done_hook, this);
}

void TwiBus::complete() {
  busy_ = false;
  avr_->data[twsr] = static_cast<std::uint8_t>((next_status_ & 0xF8) | (avr_->data[twsr] & 3));
  avr_->data[twcr] |= twint;
  if (avr_->data[twcr] & twie) avr_raise_interrupt(avr_, &vector_->v);
}

void TwiBus::stop() {
  if (target_) target_->stop();
  target_ = nullptr;
  phase_ = Phase::idle;
}

void TwiBus::write_twsr(std::uint8_t v) {
  // Only the prescaler bits are writable.
  avr_->data[twsr] = static_cast<std::uint8_t>((avr_->data[twsr] & 0xF8) | (v & 3));
}

void TwiBus::write_twcr(std::uint8_t v) {
  const std::uint8_t old = avr_->data[twcr];
  if (!(v & twen)) {
    // Switching the TWI off ends any transfer and resets its state.
    if (busy_) avr_cycle_timer_cancel(avr_, &done_hook, this);
    busy_ = false;
    start_waiting_ = false;
    stop();
    avr_->data[twsr] = static_cast<std::uint8_t>(st_no_state | (avr_->data[twsr] & 3));
    avr_->data[twcr] = static_cast<std::uint8_t>(v & ~twint);
    avr_clear_interrupt(avr_, &vector_->v);
    return;
  }
  // TWINT is cleared by writing one to it, and only then does the TWI act.
  const bool go = (v & twint) != 0;
  std::uint8_t stored = static_cast<std::uint8_t>((v & ~twint) | (go ? 0 : (old & twint)));
  avr_->data[twcr] = stored;
  if (!go) return;
  avr_clear_interrupt(avr_, &vector_->v);
  avr_->data[twcr] = stored;
  if (busy_) return;  // an operation in flight: nothing new starts
  if (v & twsto) {
    stop();
    avr_->data[twcr] = static_cast<std::uint8_t>(avr_->data[twcr] & ~twsto);  // done at once
    avr_->data[twsr] = static_cast<std::uint8_t>(st_no_state | (avr_->data[twsr] & 3));
    if (!(v & twsta)) return;
  }
  if (v & twsta) {
    if (sda_low_) {
      start_waiting_ = true;  // the bus is busy: no START, no TWINT
      return;
    }
    const bool repeated = phase_ != Phase::idle;
    phase_ = Phase::started;
    schedule(repeated ? st_rep_start : st_start, 1);
    return;
  }
  const std::uint8_t d = avr_->data[twdr];
  if (sda_low_ && phase_ != Phase::idle) {
    if (phase_ == Phase::receive || phase_ == Phase::receive_nack) {
      avr_->data[twdr] = 0x00;  // every bit reads the low SDA
      schedule((v & twea) ? st_mr_data_ack : st_mr_data_nack, 9);
    } else if (d == 0 && phase_ != Phase::started) {
      schedule(st_mt_data_ack, 9);  // zeros match the low SDA, and so does the ACK bit
    } else {
      stop();  // the first 1 bit sent meets a low SDA: the TWI leaves the bus
      schedule(st_arbitration_lost, 9);
    }
    return;
  }
  switch (phase_) {
    case Phase::started: {
      const bool read = (d & 1) != 0;
      I2cSlave* s = nullptr;
      for (I2cSlave* c : slaves_)
        if (c->address() == (d >> 1) && c->responding()) s = c;
      if (target_ && target_ != s) target_->stop();
      target_ = s;
      if (s) {
        s->start(read);
        phase_ = read ? Phase::receive : Phase::transmit;
        schedule(read ? st_mr_sla_ack : st_mt_sla_ack, 9);
      } else {
        ++nacks_;
        phase_ = read ? Phase::receive_nack : Phase::transmit_nack;
        schedule(read ? st_mr_sla_nack : st_mt_sla_nack, 9);
      }
      break;
    }
    case Phase::transmit:
      target_->write(d);
      schedule(st_mt_data_ack, 9);
      break;
    case Phase::receive:
      avr_->data[twdr] = target_->read();
      schedule((v & twea) ? st_mr_data_ack : st_mr_data_nack, 9);
      break;
    case Phase::transmit_nack:
      schedule(st_mt_data_nack, 9);
      break;
    case Phase::receive_nack:
      avr_->data[twdr] = 0xFF;  // nobody drives SDA
      schedule(st_mr_data_nack, 9);
      break;
    case Phase::idle:
      break;  // no START yet: the TWI does nothing
  }
}

}  // namespace microrov::fil
