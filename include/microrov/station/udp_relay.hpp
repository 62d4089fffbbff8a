// Relays the vehicle's MAVLink stream to a UDP port (QGroundControl and MAVProxy listen on
// 127.0.0.1:14550 by default), frame by frame, and passes what the tool sends back on to the
// vehicle: a second ground station can watch, or even command, alongside this one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace microrov::station {

class UdpRelay {
 public:
  // "PORT" or "HOST:PORT" (an IPv4 address; default host 127.0.0.1). Throws
  // std::invalid_argument for a malformed target, std::runtime_error when no socket can be made.
  explicit UdpRelay(const std::string& target);
  ~UdpRelay();
  UdpRelay(const UdpRelay&) = delete;
  UdpRelay& operator=(const UdpRelay&) = delete;

  void send(const std::uint8_t* frame, std::size_t n);  // drops silently when nobody listens
  std::vector<std::uint8_t> receive();                  // what the tool sent, without waiting
  int local_port() const;
  std::string target() const { return target_; }
  std::uint64_t sent() const { return sent_; }

 private:
  int fd_ = -1;
  std::string target_;
  std::uint64_t sent_ = 0;
  unsigned char addr_[16] = {};  // sockaddr_in of the target
};

}  // namespace microrov::station
