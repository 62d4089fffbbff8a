// Loading firmware: bad files are refused with the file named; the EEPROM image and the emulated
// clock behave as on the chip.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fil_test_support.hpp"
#include "microrov/fil/cycle_probe.hpp"
#include "microrov/fil/emulator.hpp"

namespace microrov::fil {
namespace {

using test::probe;

std::string error_of(const std::string& path) {
  try {
    Emulator e(path);
  } catch (const std::invalid_argument& ex) {
    return ex.what();
  }
  return "";
}

TEST(Emulator, RefusesAMissingFile) {
  const std::string msg = error_of("/nonexistent/fw.elf");
  EXPECT_NE(msg.find("/nonexistent/fw.elf"), std::string::npos) << msg;
}

TEST(Emulator, RefusesFilesThatAreNotAvrFirmware) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string text = (dir / "microrov_fil_not_elf.txt").string();
  std::ofstream(text) << "not firmware\n";
  EXPECT_NE(error_of(text).find("not an ELF"), std::string::npos);
  std::filesystem::remove(text);
  // A host executable is an ELF, but not for the AVR.
  const std::string host = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string msg = error_of(host);
  EXPECT_NE(msg.find(host), std::string::npos) << msg;
  EXPECT_NE(msg.find("not AVR"), std::string::npos) << msg;
}

TEST(Emulator, RefusesFirmwareBuiltForAnotherMcu) {
  const std::string msg = error_of(probe("atmega2560"));
  EXPECT_NE(msg.find("probe_atmega2560.elf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ATmega328P"), std::string::npos) << msg;
}

TEST(Emulator, RunsAt16MHzAndTakesAnEepromImage) {
  std::vector<std::uint8_t> image(1024);
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = static_cast<std::uint8_t>(i * 37 + 11);
  Emulator emu(probe("cycles"), image);
  EXPECT_EQ(emu.eeprom(), image);
  const auto wall0 = std::chrono::steady_clock::now();
  emu.run_until(cycles_per_ms * 1000);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  EXPECT_NEAR(emu.seconds(), 1.0, 1e-4);
  EXPECT_EQ(emu.resets(), 0);
  std::printf("probe_cycles: %.1f emulated s per wall s\n", 1.0 / wall);
}

}  // namespace
}  // namespace microrov::fil
