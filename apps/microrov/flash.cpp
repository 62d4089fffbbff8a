#include "flash.hpp"

#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include "cli_support.hpp"
#include "microrov/fil/emulator.hpp"
#include "microrov/io/json_text.hpp"

extern char** environ;

namespace microrov::cli {

namespace {

// Flash the firmware may use, .text + .data, as firmware.Budget checks it (firmware/CMakeLists.txt).
constexpr long flash_budget_bytes = MICROROV_FLASH_BUDGET_BYTES;

struct FlashArgs {
  std::string port, elf, hex, programmer = "arduino", avrdude = "avrdude";
  long baud = 0;
  bool dry_run = false, json = false;
};

// How avrdude reaches the chip through each programmer the docs describe (docs/flashing.md).
struct Programmer {
  const char* name;
  const char* default_port;  // nullptr: a USB programmer, found without -P
  long default_baud;         // 0: none passed
  bool bootloader;           // Optiboot cannot erase the chip: -D, as the Arduino IDE does
};
constexpr Programmer programmers[] = {
    {"arduino", "/dev/ttyACM0", 115200, true},  // Optiboot on an Uno (STK500v1)
    {"avrisp", "/dev/ttyACM0", 19200, false},   // an Arduino running ArduinoISP
    {"usbasp", nullptr, 0, false},
};

// Bytes of data in an Intel HEX file: the image's .text + .data. Errors name file and line.
long hex_image_bytes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the image");
  long bytes = 0;
  int lineno = 0;
  bool end = false;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = fmt::format("{}:{}: ", path, lineno);
    if (end) throw InputError(where + "a record after the end-of-file record");
    if (line[0] != ':' || line.size() < 11 || line.size() % 2 == 0) throw InputError(where + "not an Intel HEX record");
    std::vector<unsigned> b;
    for (std::size_t i = 1; i < line.size(); i += 2) {
      unsigned v = 0;
      for (char c : line.substr(i, 2)) {
        if (!std::isxdigit(static_cast<unsigned char>(c))) throw InputError(where + "not an Intel HEX record (a non-hex digit)");
        v = v * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : std::tolower(c) - 'a' + 10);
      }
      b.push_back(v);
    }
    if (b.size() != b[0] + 5u) throw InputError(where + fmt::format("the record says {} data bytes and holds {}", b[0], b.size() - 5));
    unsigned sum = 0;
    for (unsigned v : b) sum += v;
    if (sum % 256 != 0) throw InputError(where + "bad checksum");
    if (b[3] == 0x00) bytes += b[0];
    if (b[3] == 0x01) end = true;
  }
  if (!end) throw InputError(path + ": no end-of-file record (a truncated image?)");
  return bytes;
}

// Runs argv with its stdout sent to stderr (stdout is ours: the summary or --json); its exit code.
int run_program(const std::vector<std::string>& argv, const std::string& option) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0)
    throw std::runtime_error(fmt::format("{}: cannot run {}: {} (install it, or name it with {})", option, argv[0],
                                         std::strerror(err), option));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(fmt::format("{}: waiting for {}: {}", option, argv[0], std::strerror(errno)));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// A scratch file removed when the command ends, however it ends.
struct TempFile {
  std::string path;
  ~TempFile() {
    if (!path.empty()) std::filesystem::remove(path);
  }
};

void run(const FlashArgs& a) {
  if (!a.elf.empty() && !a.hex.empty()) throw InputError("--elf and --hex: name one image");
  const Programmer* known = nullptr;
  for (const Programmer& p : programmers)
    if (a.programmer == p.name) known = &p;
  // Another programmer gets -P and -b only when given: avrdude knows its defaults.
  std::string port = a.port;
  if (port.empty() && known && known->default_port) port = known->default_port;
  // A device path that is not there: a cable or a name to fix, said before avrdude times out.
  if (port.find('/') != std::string::npos && !std::filesystem::exists(port))
    throw InputError("--port: " + port + ": no such device (is the board plugged in? see ls /dev/ttyACM* /dev/ttyUSB*)");
  const long baud = a.baud > 0 ? a.baud : known ? known->default_baud : 0;

  std::string elf = a.elf;
  if (a.hex.empty() && elf.empty()) {
    elf = fil::default_firmware_elf();
    if (elf.empty()) throw InputError("--elf: this build has no firmware; name the firmware ELF or HEX");
  }
  TempFile converted;
  std::string image = a.hex;
  if (!elf.empty()) {
    if (!std::filesystem::is_regular_file(elf)) throw InputError("--elf: " + elf + ": no such file (build the firmware target)");
    // The flash image as the build writes it: no EEPROM section.
    converted.path = (std::filesystem::temp_directory_path() / fmt::format("microrov_flash_{}.hex", ::getpid())).string();
    if (run_program({"avr-objcopy", "-O", "ihex", "-R", ".eeprom", elf, converted.path}, "avr-objcopy") != 0)
      throw std::runtime_error("avr-objcopy failed on " + elf + " (is it an AVR ELF?)");
    image = converted.path;
  } else if (!std::filesystem::is_regular_file(image)) {
    throw InputError("--hex: " + image + ": no such file");
  }
  const std::string shown = elf.empty() ? image : elf;
  const long bytes = hex_image_bytes(image);
  if (bytes > flash_budget_bytes)
    throw InputError(fmt::format("{}: {} bytes of flash, over the budget of {} (Optiboot's 512 B and the builder's margin "
                                 "are kept free): not flashed",
                                 shown, bytes, flash_budget_bytes));

  // avrdude verifies what it wrote by reading it back (no -V); -n writes nothing.
  std::vector<std::string> argv = {a.avrdude, "-c", a.programmer, "-p", "m328p"};
  if (!port.empty()) argv.insert(argv.end(), {"-P", port});
  if (baud > 0) argv.insert(argv.end(), {"-b", std::to_string(baud)});
  if (known && known->bootloader) argv.push_back("-D");
  if (a.dry_run) argv.push_back("-n");
  argv.insert(argv.end(), {"-U", "flash:w:" + image + ":i"});
  std::string command;
  for (const std::string& w : argv) command += (command.empty() ? "" : " ") + w;
  if (!a.json) fmt::print("{}: {} / {} bytes of flash\n{}\n", shown, bytes, flash_budget_bytes, command);
  std::fflush(stdout);
  const int rc = run_program(argv, "--avrdude");
  if (rc != 0)
    throw std::runtime_error(fmt::format("avrdude failed (exit {}) writing {} through {} with programmer {}: see its messages above",
                                         rc, shown, port.empty() ? "usb" : port, a.programmer));
  if (a.json) {
    std::cout << io::json_text(nlohmann::json{{"image", shown},
                                              {"flash_bytes", bytes},
                                              {"flash_budget_bytes", flash_budget_bytes},
                                              {"programmer", a.programmer},
                                              {"port", port},
                                              {"baud", baud},
                                              {"dry_run", a.dry_run},
                                              {"verified", !a.dry_run},
                                              {"avrdude", argv}})
              << "\n";
  } else {
    fmt::print("{}\n", a.dry_run ? "dry run: avrdude reached the chip and wrote nothing" : "written and verified");
  }
}

}  // namespace

void add_flash(CLI::App& app) {
  auto args = std::make_shared<FlashArgs>();
  CLI::App* sub = app.add_subcommand("flash", "Write the firmware to the vehicle's ATmega328P with avrdude and verify it");
  sub->add_option("--port", args->port, "Serial device or avrdude port (default: /dev/ttyACM0; none for usbasp)");
  sub->add_option("--elf", args->elf, "Firmware ELF (default: the one this build produced)");
  sub->add_option("--hex", args->hex, "Firmware as Intel HEX instead of an ELF");
  sub->add_option("--programmer", args->programmer, "avrdude programmer: arduino (Optiboot), avrisp, usbasp, or another avrdude -c name")
      ->default_val("arduino");
  sub->add_option("--baud", args->baud, "Serial speed (default: 115200 for arduino, 19200 for avrisp)")->check(CLI::Range(1, 4000000));
  sub->add_flag("--dry-run", args->dry_run, "Pass avrdude -n: talk to the chip, write nothing");
  sub->add_option("--avrdude", args->avrdude, "The avrdude program")->default_val("avrdude");
  sub->add_flag("--json", args->json, "Print a JSON summary (the avrdude command line among it)");
  sub->callback([args] { run(*args); });
}

}  // namespace microrov::cli
