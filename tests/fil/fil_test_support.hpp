// Shared pieces of the FIL tests: the probe firmwares' paths and running until a condition.
#pragma once

#include <string>

#include "microrov/fil/emulator.hpp"

namespace microrov::fil::test {

inline std::string probe(const std::string& name) { return std::string(MICROROV_FIL_PROBE_DIR) + "/probe_" + name + ".elf"; }

// Runs 0.1 ms at a time until done() or timeout_s of emulated time; returns done().
template <typename Done>
bool run_until(Emulator& emu, double timeout_s, Done done) {
  const double end = emu.seconds() + timeout_s;
  while (emu.seconds() < end) {
    if (done()) return true;
    emu.run_for(cycles_per_ms / 10);
  }
  return done();
}

}  // namespace microrov::fil::test
