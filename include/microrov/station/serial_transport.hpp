// A serial port to the vehicle (a USB adapter such as /dev/ttyUSB0, or a pseudo-terminal): raw
// 8N1 at the given baud rate, read without blocking longer than asked. A port that goes away
// (adapter unplugged, pty closed) is reopened once a second until it returns. Writes never wait:
// what the port cannot take now waits in a queue of queue_limit bytes (a third of a second at
// 115200 baud; a single larger send is begun when the queue is empty), written as the port
// drains; a send that does not fit is dropped whole and counted, so a vehicle that stops
// reading cannot stall the station's loop.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "microrov/station/transport.hpp"

namespace microrov::station {

class SerialTransport final : public Transport {
 public:
  // Throws std::runtime_error naming the device when it cannot be opened or the baud rate is
  // not one termios knows (9600 .. 921600).
  SerialTransport(std::string device, unsigned baud);
  ~SerialTransport() override;
  SerialTransport(const SerialTransport&) = delete;
  SerialTransport& operator=(const SerialTransport&) = delete;

  static constexpr std::size_t queue_limit = 4096;

  void send(const std::uint8_t* data, std::size_t n) override;
  std::uint64_t bytes_unsent() const override { return unsent_; }
  std::vector<std::uint8_t> advance(double dt_s) override;
  double now_s() const override;
  bool real_time() const override { return true; }
  bool open() const override { return fd_ >= 0; }
  std::string describe() const override;
  int reopens() const { return reopens_; }

 private:
  void open_port();  // throws on failure
  void close_port();
  void flush();  // as much of the queue as the port takes now

  std::string device_;
  unsigned baud_;
  int fd_ = -1;
  int reopens_ = 0;
  std::vector<std::uint8_t> queue_;
  std::uint64_t unsent_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point next_try_{};
};

}  // namespace microrov::station
