// Cycle accounting of the firmware's control step: the firmware writes GPIOR0 = 1 when a step
// starts and 0 when it ends (hardware contract); each 1 -> 0 pair is one step of
// (cycle at the 0 write - cycle at the 1 write) cycles.
#pragma once

#include <cstdint>
#include <vector>

#include "microrov/fil/emulator.hpp"

namespace microrov::fil {

struct CycleStats {
  std::uint64_t steps = 0;
  std::uint64_t max = 0;
  double mean = 0.0;
};

class CycleProbe {
 public:
  explicit CycleProbe(Emulator& emu);
  ~CycleProbe();
  CycleProbe(const CycleProbe&) = delete;
  CycleProbe& operator=(const CycleProbe&) = delete;

  CycleStats stats() const;
  const std::vector<std::uint32_t>& steps() const { return steps_; }
  void clear() { steps_.clear(); }
  // Steps ignored from the start (boot-time steps, e.g. the first after parameter loading).
  void skip_first(std::size_t n) { skip_ = n; }

  // For the I/O write hook.
  void on_write(std::uint8_t value, std::uint64_t cycle);

 private:
  Emulator& emu_;
  std::vector<std::uint32_t> steps_;
  std::size_t skip_ = 0;
  bool in_step_ = false;
  std::uint64_t start_ = 0;
};

}  // namespace microrov::fil
