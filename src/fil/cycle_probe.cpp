#include "microrov/fil/cycle_probe.hpp"

#include <sim_avr.h>
#include <sim_io.h>

#include <algorithm>
#include <numeric>

namespace microrov::fil {

namespace {
void gpior0_write(avr_t* avr, avr_io_addr_t addr, std::uint8_t v, void* param) {
  avr->data[addr] = v;  // a write hook owns the store
  static_cast<CycleProbe*>(param)->on_write(v, avr->cycle);
}
}  // namespace

CycleProbe::CycleProbe(Emulator& emu) : emu_(emu) { avr_register_io_write(emu.avr(), reg::gpior0, &gpior0_write, this); }

CycleProbe::~CycleProbe() {
  // GPIOR0 back to a plain register.
  auto& io = emu_.avr()->io[AVR_DATA_TO_IO(reg::gpior0)];
  io.w.c = nullptr;
  io.w.param = nullptr;
}

void CycleProbe::on_write(std::uint8_t value, std::uint64_t cycle) {
  if (value != 0) {
    if (!in_step_) start_ = cycle;
    in_step_ = true;
  } else if (in_step_) {
    in_step_ = false;
    steps_.push_back(static_cast<std::uint32_t>(cycle - start_));
  }
}

CycleStats CycleProbe::stats() const {
  CycleStats s;
  if (steps_.size() <= skip_) return s;
  const auto first = steps_.begin() + static_cast<std::ptrdiff_t>(skip_);
  s.steps = static_cast<std::uint64_t>(steps_.end() - first);
  s.max = *std::max_element(first, steps_.end());
  s.mean = std::accumulate(first, steps_.end(), 0.0) / static_cast<double>(s.steps);
  return s;
}

}  // namespace microrov::fil
