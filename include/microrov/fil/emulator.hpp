// The ATmega328P of the vehicle in simavr: loads the firmware ELF, runs emulated cycles, and
// gives the device models access to the MCU. Emulated time is cycles / 16 MHz.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct avr_t;

namespace microrov::fil {

class TwiBus;

constexpr std::uint32_t cpu_hz = 16'000'000;
constexpr std::uint64_t cycles_per_ms = cpu_hz / 1000;

class Emulator {
 public:
  // Reads elf_path (an AVR ELF built for the ATmega328P), loads it and resets the MCU, with the
  // contract's 16 MHz set explicitly. A missing file, a non-AVR ELF or one built for another MCU
  // throws std::invalid_argument naming the file. eeprom, when not empty, replaces the EEPROM
  // contents (from offset 0) before the first instruction runs.
  explicit Emulator(const std::string& elf_path, const std::vector<std::uint8_t>& eeprom = {});
  ~Emulator();
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;

  // Runs until the cycle counter reaches at least `cycle`. Throws std::runtime_error naming the
  // firmware when the CPU stops for good (crash, sleep with interrupts off, a `break`).
  void run_until(std::uint64_t cycle);
  void run_for(std::uint64_t cycles) { run_until(cycle() + cycles); }

  std::uint64_t cycle() const;
  double seconds() const { return static_cast<double>(cycle()) / cpu_hz; }

  // Data space (registers, I/O at 0x20.., SRAM at 0x100..).
  std::uint8_t data(std::uint16_t address) const;
  std::vector<std::uint8_t> eeprom() const;

  // Resets after power-on (the watchdog's, or the firmware's own through it).
  int resets() const { return resets_; }
  const std::string& path() const { return path_; }
  avr_t* avr() const { return avr_; }

  // The TWI peripheral and its bus, where the I2C chip models attach.
  TwiBus& twi() { return *twi_; }

  // Called by the reset hook.
  void note_reset();

 private:
  avr_t* avr_ = nullptr;
  std::string path_;
  int resets_ = 0;
  std::unique_ptr<TwiBus> twi_;
};

// The firmware ELF the build produced (empty when the build had none).
std::string default_firmware_elf();

// Data-space addresses of the ATmega328P registers the models use.
namespace reg {
constexpr std::uint16_t pinb = 0x23, ddrb = 0x24, portb = 0x25;
constexpr std::uint16_t pind = 0x29, ddrd = 0x2A, portd = 0x2B;
constexpr std::uint16_t gpior0 = 0x3E;
constexpr std::uint16_t tccr0a = 0x44, tccr0b = 0x45, ocr0a = 0x47, ocr0b = 0x48;
constexpr std::uint16_t tccr1a = 0x80, tccr1b = 0x81, ocr1al = 0x88, ocr1ah = 0x89;
constexpr std::uint16_t ucsr0a = 0xC0, ucsr0b = 0xC1, ubrr0l = 0xC4, ubrr0h = 0xC5;
}  // namespace reg

}  // namespace microrov::fil
