// Host names and URLs of the dashboard, for its loader (dashboard.cpp) and its HTTP server
// (dashboard_http.cpp).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>

#include <cctype>
#include <string>
#include <string_view>

namespace microrov::station {

inline bool is_loopback(const std::string& host) {
  if (host == "localhost") return true;
  in_addr a4{};
  if (::inet_pton(AF_INET, host.c_str(), &a4) == 1) return (ntohl(a4.s_addr) >> 24) == 127;
  in6_addr a6{};
  if (::inet_pton(AF_INET6, host.c_str(), &a6) == 1) {
    if (IN6_IS_ADDR_LOOPBACK(&a6)) return true;
    return IN6_IS_ADDR_V4MAPPED(&a6) && a6.s6_addr[12] == 127;  // ::ffff:127.x.y.z
  }
  return false;
}

inline bool is_ipv6_literal(const std::string& host) { return host.find(':') != std::string::npos; }

// RFC 3986 unreserved characters pass, everything else as %XX.
inline std::string percent_encode(std::string_view s) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += c;
    } else {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 0x0F];
    }
  }
  return out;
}

}  // namespace microrov::station
