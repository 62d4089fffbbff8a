// Shared pieces of the FIL tests: the probe firmwares' paths, running until a condition and
// MAVLink frames appended to a byte stream.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "microrov/fil/emulator.hpp"
#include "microrov/link/link.hpp"

namespace microrov::fil::test {

// Appended in place: GCC 12's -Warray-bounds misreads the inlined chain of operator+ at -O3.
inline std::string probe(const std::string& name) {
  std::string path = MICROROV_FIL_PROBE_DIR;
  path += "/probe_";
  path += name;
  path += ".elf";
  return path;
}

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

template <typename Msg>
void append(std::vector<std::uint8_t>& out, link::Sender& s, const Msg& m) {
  std::uint8_t buf[link::frame_capacity<Msg>()];
  const std::uint16_t n = s.encode(buf, m);
  for (std::size_t i = 0; i < n && i < sizeof buf; ++i) out.push_back(buf[i]);
}

}  // namespace microrov::fil::test
