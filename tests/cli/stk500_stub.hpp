// A stand-in for an ATmega328P running Optiboot, on a pseudo-terminal: the STK500v1 subset
// avrdude's `arduino` programmer speaks (sync, parameters, device settings, program mode,
// signature, load address, program and read page), with a flash memory that a write fills and a
// read returns, so that avrdude's own verification runs. `corrupt_reads` flips a bit of every
// page read back: a chip whose flash does not take the image.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace microrov::testing {

class Stk500Stub {
 public:
  explicit Stk500Stub(bool corrupt_reads = false) : corrupt_(corrupt_reads), flash_(32768, 0xff) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) return;
    port_ = ::ptsname(master_);
    // Held open so that the master reads block between avrdude's opens instead of failing.
    slave_ = ::open(port_.c_str(), O_RDWR | O_NOCTTY);
    termios t{};
    ::tcgetattr(slave_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
    thread_ = std::thread([this] { serve(); });
  }
  ~Stk500Stub() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
  }
  Stk500Stub(const Stk500Stub&) = delete;
  Stk500Stub& operator=(const Stk500Stub&) = delete;

  const std::string& port() const { return port_; }  // empty: no pseudo-terminal
  int pages_written() const { return pages_written_; }
  int pages_read() const { return pages_read_; }
  std::uint8_t flash(std::size_t address) const { return flash_[address]; }

 private:
  static constexpr std::uint8_t insync = 0x14, ok = 0x10, eop = 0x20;

  // One byte from avrdude; false when the stub is being stopped.
  bool get(std::uint8_t& b) {
    while (!stop_) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 20) > 0 && ::read(master_, &b, 1) == 1) return true;
    }
    return false;
  }
  bool skip(int n) {
    std::uint8_t b = 0;
    for (int i = 0; i < n; ++i)
      if (!get(b)) return false;
    return true;
  }
  void put(const std::vector<std::uint8_t>& bytes) {
    if (::write(master_, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) stop_ = true;
  }
  // The end of a command, then the reply in INSYNC .. OK.
  bool answer(std::vector<std::uint8_t> body) {
    std::uint8_t b = 0;
    if (!get(b)) return false;
    if (b != eop) {
      put({0x15});  // NOSYNC
      return true;
    }
    body.insert(body.begin(), insync);
    body.push_back(ok);
    put(body);
    return true;
  }

  void serve() {
    std::uint32_t address = 0;  // bytes
    std::uint8_t cmd = 0;
    while (get(cmd)) {
      std::uint8_t a = 0, b = 0, c = 0;
      bool alive = true;
      switch (cmd) {
        case 0x41:  // GET_PARAMETER: Optiboot 8.0's version
          alive = get(a) && answer({static_cast<std::uint8_t>(a == 0x81 ? 8 : a == 0x82 ? 0 : 3)});
          break;
        case 0x42:  // SET_DEVICE: 20 bytes of settings
          alive = skip(20) && answer({});
          break;
        case 0x45:  // SET_DEVICE_EXT: a count, then count - 1 bytes
          alive = get(a) && skip(a - 1) && answer({});
          break;
        case 0x55:  // LOAD_ADDRESS, in words, low byte first
          alive = get(a) && get(b) && answer({});
          address = 2u * (a | (b << 8));
          break;
        case 0x56:  // UNIVERSAL (an SPI instruction): answered with 0
          alive = skip(4) && answer({0x00});
          break;
        case 0x64: {  // PROG_PAGE: length (big-endian), memory, data
          alive = get(a) && get(b) && get(c);
          const unsigned n = (a << 8) | b;
          for (unsigned i = 0; alive && i < n; ++i) {
            std::uint8_t d = 0;
            alive = get(d);
            if (c == 'F' && address + i < flash_.size()) flash_[address + i] = d;
          }
          if (alive && c == 'F') ++pages_written_;
          alive = alive && answer({});
          break;
        }
        case 0x74: {  // READ_PAGE
          alive = get(a) && get(b) && get(c);
          const unsigned n = (a << 8) | b;
          std::vector<std::uint8_t> page;
          for (unsigned i = 0; i < n; ++i) page.push_back(address + i < flash_.size() ? flash_[address + i] : 0xff);
          if (corrupt_ && !page.empty()) page[0] ^= 0x01;
          if (c == 'F') ++pages_read_;
          alive = alive && answer(page);
          break;
        }
        case 0x75:  // READ_SIGN: the ATmega328P
          alive = answer({0x1e, 0x95, 0x0f});
          break;
        default:  // GET_SYNC, ENTER/LEAVE_PROGMODE, CHIP_ERASE, ...: nothing to do
          alive = answer({});
      }
      if (!alive) return;
    }
  }

  bool corrupt_;
  std::vector<std::uint8_t> flash_;
  int master_ = -1, slave_ = -1;
  std::string port_;
  std::atomic<bool> stop_{false};
  std::atomic<int> pages_written_{0}, pages_read_{0};
  std::thread thread_;
};

}  // namespace microrov::testing
