// Relays the vehicle's MAVLink stream to a UDP port (QGroundControl and MAVProxy listen on
// 127.0.0.1:14550 by default), frame by frame, and passes what that tool sends back on to the
// vehicle: a second ground station can watch, or even command, alongside this one. Only that
// tool: the socket is bound to the address this computer reaches HOST from (the loopback
// interface for a loopback HOST), and a datagram from any other sender is refused and counted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace microrov::station {

// Whose datagrams the relay passes on to the vehicle.
enum class UdpAccept {
  target,  // the configured HOST:PORT only (a tool that sends from the port it listens on)
  first,   // the first sender from HOST, any port; the relay then talks to it alone
};

class UdpRelay {
 public:
  // "PORT" or "HOST:PORT" (an IPv4 address; default host 127.0.0.1). Throws
  // std::invalid_argument for a malformed target, std::runtime_error when no socket can be made
  // or HOST cannot be reached.
  explicit UdpRelay(const std::string& target, UdpAccept accept = UdpAccept::target);
  ~UdpRelay();
  UdpRelay(const UdpRelay&) = delete;
  UdpRelay& operator=(const UdpRelay&) = delete;

  void send(const std::uint8_t* frame, std::size_t n);  // drops silently when nobody listens
  std::vector<std::uint8_t> receive();                  // what the peer sent, without waiting
  int local_port() const;
  std::string local_address() const;  // "127.0.0.1:PORT", where the relay sends from
  std::string target() const { return target_; }
  std::string peer() const;  // whom it accepts from: "HOST:PORT", or "the first sender from HOST" until one is heard
  std::uint64_t sent() const { return sent_; }
  std::uint64_t refused() const { return refused_; }  // datagrams from anyone else

 private:
  int fd_ = -1;
  std::string target_;
  UdpAccept accept_;
  bool locked_ = false;  // UdpAccept::first: a peer was heard
  std::uint64_t sent_ = 0, refused_ = 0;
  std::uint32_t host_ = 0;  // network order
  std::uint16_t port_ = 0;  // network order; the peer's once locked
};

}  // namespace microrov::station
