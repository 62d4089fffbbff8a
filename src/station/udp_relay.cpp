#include "microrov/station/udp_relay.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace microrov::station {

namespace {
sockaddr_in address(std::uint32_t host, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = host;
  a.sin_port = port;
  return a;
}

std::string text_of(const sockaddr_in& a) {
  char buf[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &a.sin_addr, buf, sizeof buf);
  return std::string(buf) + ":" + std::to_string(ntohs(a.sin_port));
}

// The local address the kernel would send to `to` from: a connected datagram socket's name.
std::uint32_t local_address_for(const sockaddr_in& to, const std::string& target) {
  const int probe = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (probe < 0) throw std::runtime_error(std::string("--udp: no socket: ") + std::strerror(errno));
  sockaddr_in local{};
  socklen_t len = sizeof local;
  const bool ok = ::connect(probe, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0 &&
                  ::getsockname(probe, reinterpret_cast<sockaddr*>(&local), &len) == 0;
  const int e = errno;
  ::close(probe);
  if (!ok) throw std::runtime_error("--udp: '" + target + "': cannot be reached from this computer: " + std::strerror(e));
  return local.sin_addr.s_addr;
}
}  // namespace

UdpRelay::UdpRelay(const std::string& target, UdpAccept accept) : accept_(accept) {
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
  in_addr h{};
  if (::inet_pton(AF_INET, host.c_str(), &h) != 1)
    throw std::invalid_argument("--udp: '" + target + "': '" + host + "' is not an IPv4 address");
  if (h.s_addr == htonl(INADDR_ANY) || h.s_addr == htonl(INADDR_BROADCAST))
    throw std::invalid_argument("--udp: '" + target + "': '" + host + "' is not one peer's address");
  host_ = h.s_addr;
  port_ = htons(static_cast<std::uint16_t>(p));
  target_ = host + ":" + std::to_string(p);
  const sockaddr_in local = address(local_address_for(address(host_, port_), target), 0);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("--udp: no socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("--udp: cannot bind " + text_of(local) + ": " + std::strerror(e));
  }
}

UdpRelay::~UdpRelay() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpRelay::send(const std::uint8_t* frame, std::size_t n) {
  const sockaddr_in a = address(host_, port_);
  if (::sendto(fd_, frame, n, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a) == static_cast<ssize_t>(n)) ++sent_;
}

std::vector<std::uint8_t> UdpRelay::receive() {
  std::vector<std::uint8_t> out;
  std::uint8_t buf[2048];
  for (;;) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t r = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) break;  // EAGAIN: nothing more; ECONNREFUSED: the tool is not listening yet
    const bool from_host = len == sizeof from && from.sin_family == AF_INET && from.sin_addr.s_addr == host_;
    if (from_host && accept_ == UdpAccept::first && !locked_) {
      port_ = from.sin_port;
      locked_ = true;
    }
    if (!from_host || from.sin_port != port_) {
      ++refused_;
      continue;
    }
    out.insert(out.end(), buf, buf + r);
  }
  return out;
}

int UdpRelay::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

std::string UdpRelay::local_address() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return "?";
  return text_of(a);
}

std::string UdpRelay::peer() const {
  const sockaddr_in a = address(host_, port_);
  if (accept_ == UdpAccept::first && !locked_) {
    const std::string t = text_of(a);
    return "the first sender from " + t.substr(0, t.rfind(':'));
  }
  return text_of(a);
}

}  // namespace microrov::station
