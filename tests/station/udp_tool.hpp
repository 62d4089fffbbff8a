// Another MAVLink tool on the loopback for the relay's tests: its UDP socket and its commands.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdint>
#include <vector>

#include "microrov/link/frame.hpp"
#include "microrov/link/messages.hpp"

namespace microrov::station {

// A non-blocking UDP socket bound to 127.0.0.1 on a free port (in `bound`), or -1.
inline int udp_socket(sockaddr_in& bound) {
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  bound = {};
  bound.sin_family = AF_INET;
  bound.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&bound), sizeof bound) != 0) return -1;
  socklen_t len = sizeof bound;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&bound), &len);
  return s;
}

// ARM for vehicle 1, as a tool of system id `sysid` sends it (QGroundControl: 255, MAVProxy: 250).
inline std::vector<std::uint8_t> arm_frame(std::uint8_t sysid) {
  link::Sender tool(sysid, 190);
  link::CommandLong c;
  c.command = link::mav_cmd_component_arm_disarm;
  c.param[0] = 1.0f;
  c.target_system = 1;
  std::uint8_t buf[link::frame_capacity<link::CommandLong>()];
  const std::uint16_t n = tool.encode(buf, c);
  return {buf, buf + n};
}

}  // namespace microrov::station
