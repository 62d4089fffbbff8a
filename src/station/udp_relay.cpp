#include "microrov/station/udp_relay.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace microrov::station {

UdpRelay::UdpRelay(const std::string& target) {
  std::string host = "127.0.0.1", port = target;
  const std::size_t colon = target.rfind(':');
  if (colon != std::string::npos) {
    host = target.substr(0, colon);
    port = target.substr(colon + 1);
  }
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 1 || p > 65535)
    throw std::invalid_argument("--udp: '" + target + "': the port must be 1 .. 65535");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(p));
  if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1)
    throw std::invalid_argument("--udp: '" + target + "': '" + host + "' is not an IPv4 address");
  static_assert(sizeof a <= sizeof addr_, "sockaddr_in fits");
  std::memcpy(addr_, &a, sizeof a);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("--udp: no socket: ") + std::strerror(errno));
  target_ = host + ":" + std::to_string(p);
}

UdpRelay::~UdpRelay() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpRelay::send(const std::uint8_t* frame, std::size_t n) {
  sockaddr_in a;
  std::memcpy(&a, addr_, sizeof a);
  if (::sendto(fd_, frame, n, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a) == static_cast<ssize_t>(n)) ++sent_;
}

std::vector<std::uint8_t> UdpRelay::receive() {
  std::vector<std::uint8_t> out;
  std::uint8_t buf[2048];
  for (ssize_t r; (r = ::recv(fd_, buf, sizeof buf, 0)) > 0;) out.insert(out.end(), buf, buf + r);
  return out;
}

int UdpRelay::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

}  // namespace microrov::station
