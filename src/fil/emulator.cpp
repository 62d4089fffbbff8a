#include "microrov/fil/emulator.hpp"

#include <sim_avr.h>
#include <sim_elf.h>
#include <avr_eeprom.h>
#include <avr_uart.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>

#include "microrov/fil/twi_bus.hpp"

namespace microrov::fil {

namespace {

constexpr std::uint16_t em_avr = 83;         // ELF e_machine of the AVR
constexpr std::uint32_t ef_avr_mach = 0x7F;  // e_flags: the AVR architecture
constexpr std::uint32_t avr5 = 5;            // ATmega328P's architecture
constexpr std::uint32_t flash_bytes = 32768;

// simavr reports through a global logger: keep only its errors, on stderr.
void quiet_logger(avr_t*, const int level, const char* format, va_list ap) {
  if (level > LOG_ERROR) return;
  std::fputs("simavr: ", stderr);
  std::vfprintf(stderr, format, ap);
}

// The emulator reports being reset (watchdog, or power-on) through avr->reset; simavr has no
// user pointer there, so map the MCU back to its Emulator.
std::mutex registry_mutex;
std::map<avr_t*, std::pair<Emulator*, void (*)(avr_t*)>>& registry() {
  static std::map<avr_t*, std::pair<Emulator*, void (*)(avr_t*)>> r;
  return r;
}

void reset_hook(avr_t* avr) {
  std::pair<Emulator*, void (*)(avr_t*)> entry{nullptr, nullptr};
  {
    const std::lock_guard<std::mutex> lock(registry_mutex);
    const auto it = registry().find(avr);
    if (it != registry().end()) entry = it->second;
  }
  if (entry.second) entry.second(avr);
  if (entry.first) entry.first->note_reset();
}

// The firmware runs as fast as the host allows: no wall-clock sleeping while the AVR sleeps.
void no_sleep(avr_t*, avr_cycle_count_t) {}

void check_elf_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the firmware ELF");
  unsigned char h[52] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (in.gcount() < static_cast<std::streamsize>(sizeof h) || std::memcmp(h, "\x7f" "ELF", 4) != 0)
    throw std::invalid_argument(path + ": not an ELF file");
  if (h[4] != 1 || h[5] != 1) throw std::invalid_argument(path + ": not a 32-bit little-endian ELF (not AVR firmware)");
  const std::uint16_t machine = static_cast<std::uint16_t>(h[18] | (h[19] << 8));
  if (machine != em_avr)
    throw std::invalid_argument(path + ": ELF machine " + std::to_string(machine) + " is not AVR (83)");
  const std::uint32_t flags = static_cast<std::uint32_t>(h[36]) | (static_cast<std::uint32_t>(h[37]) << 8) |
                              (static_cast<std::uint32_t>(h[38]) << 16) | (static_cast<std::uint32_t>(h[39]) << 24);
  if ((flags & ef_avr_mach) != avr5)
    throw std::invalid_argument(path + ": built for AVR architecture avr" + std::to_string(flags & ef_avr_mach) +
                                ", not avr5 (ATmega328P)");
}

}  // namespace

Emulator::Emulator(const std::string& elf_path, const std::vector<std::uint8_t>& eeprom) : path_(elf_path) {
  check_elf_header(elf_path);
  avr_global_logger_set(&quiet_logger);
  elf_firmware_t fw;
  std::memset(&fw, 0, sizeof fw);
  if (elf_read_firmware(elf_path.c_str(), &fw) != 0)
    throw std::invalid_argument(elf_path + ": simavr cannot read this ELF");
  // The MCU takes copies of these; the symbol table stays (a tracing build may point into it).
  const auto release = [&fw] {
    std::free(fw.flash);
    std::free(fw.eeprom);
    std::free(fw.fuse);
    std::free(fw.lockbits);
  };
  if (fw.mmcu[0] != '\0' && std::strcmp(fw.mmcu, "atmega328p") != 0) {
    const std::string mcu = fw.mmcu;
    release();
    throw std::invalid_argument(elf_path + ": its MCU section names '" + mcu + "', not atmega328p");
  }
  if (fw.flashsize > flash_bytes) {
    const std::uint32_t size = fw.flashsize;
    release();
    throw std::invalid_argument(elf_path + ": " + std::to_string(size) + " bytes of flash do not fit the ATmega328P");
  }
  std::strcpy(fw.mmcu, "atmega328p");
  fw.frequency = cpu_hz;
  avr_ = avr_make_mcu_by_name("atmega328p");
  if (!avr_) {
    release();
    throw std::runtime_error("simavr has no atmega328p core");
  }
  avr_init(avr_);
  avr_->frequency = cpu_hz;
  avr_->log = LOG_ERROR;
  avr_load_firmware(avr_, &fw);
  release();
  avr_->sleep = &no_sleep;
  // Neither print the firmware's output lines on the console nor sleep while it polls UDR.
  std::uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~static_cast<std::uint32_t>(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  if (!eeprom.empty()) {
    if (eeprom.size() > 1024) throw std::invalid_argument("EEPROM image larger than the ATmega328P's 1024 bytes");
    std::vector<std::uint8_t> copy = eeprom;
    avr_eeprom_desc_t d{copy.data(), 0, static_cast<std::uint32_t>(copy.size())};
    avr_ioctl(avr_, AVR_IOCTL_EEPROM_SET, &d);
  }
  twi_ = std::make_unique<TwiBus>(avr_);
  {
    const std::lock_guard<std::mutex> lock(registry_mutex);
    registry()[avr_] = {this, avr_->reset};
  }
  avr_->reset = &reset_hook;
}

void Emulator::note_reset() {
  ++resets_;
  if (twi_) twi_->reset();
}

Emulator::~Emulator() {
  if (!avr_) return;
  {
    const std::lock_guard<std::mutex> lock(registry_mutex);
    registry().erase(avr_);
  }
  twi_.reset();
  avr_terminate(avr_);
  std::free(avr_);
}

void Emulator::run_until(std::uint64_t target) {
  while (avr_->cycle < target) {
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed)
      throw std::runtime_error(path_ + ": the emulated MCU stopped (" + (state == cpu_Done ? "done" : "crashed") +
                               ") at cycle " + std::to_string(avr_->cycle) + ", pc 0x" +
                               [&] { char b[16]; std::snprintf(b, sizeof b, "%x", avr_->pc); return std::string(b); }());
  }
}

std::uint64_t Emulator::cycle() const { return avr_->cycle; }

std::uint8_t Emulator::data(std::uint16_t address) const { return avr_->data[address]; }

std::vector<std::uint8_t> Emulator::eeprom() const {
  std::vector<std::uint8_t> out(1024);
  avr_eeprom_desc_t d{out.data(), 0, 1024};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &d);
  if (d.ee && d.ee != out.data()) std::memcpy(out.data(), d.ee, 1024);  // some versions return a pointer
  return out;
}

std::string default_firmware_elf() { return MICROROV_DEFAULT_FIRMWARE_ELF; }

}  // namespace microrov::fil
