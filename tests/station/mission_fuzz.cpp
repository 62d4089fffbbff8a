// libFuzzer entry point for the mission parser (built with clang only, see CMakeLists.txt).
// Whatever the text, parse_mission either returns a mission every step of which keeps the
// station's ranges and bounds (mission_invariants.hpp), or throws std::runtime_error with a
// message that begins with the mission's name. Any other exception, a crash or a hang is a
// finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "mission_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace station = microrov::station;
  static const std::string path = "fuzz/mission.toml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (!station::mission_violation(station::parse_mission(text, path)).empty()) __builtin_trap();
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path, 0) != 0) __builtin_trap();
  }
  return 0;
}
