// Text from the vehicle (STATUSTEXT, NAMED_VALUE_FLOAT names, parameter ids) is bytes the
// station did not choose: made printable once, where it enters the station, so that no log,
// terminal line or page that shows it can be steered by it. Control characters (C0, DEL, C1),
// bytes that are not UTF-8 and the backslash itself become \xNN (\\ for the backslash); the
// rest of UTF-8 passes unchanged.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace microrov::station {

inline std::string printable_text(std::string_view bytes) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size());
  auto escape = [&](unsigned char c) {
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 0x0F];
  };
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
  const auto continuation = [&](std::size_t i) { return i < bytes.size() && (byte(i) & 0xC0) == 0x80; };
  for (std::size_t i = 0; i < bytes.size();) {
    const unsigned char c = byte(i);
    if (c == '\\') {
      out += "\\\\";
      ++i;
      continue;
    }
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7F) escape(c);
      else out += static_cast<char>(c);
      ++i;
      continue;
    }
    // A UTF-8 sequence: its length from the lead byte, then the shortest-form, surrogate and
    // range rules of RFC 3629 on the second byte.
    std::size_t n = 0;
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c >= 0xE0 && c <= 0xEF) n = 3;
    else if (c >= 0xF0 && c <= 0xF4) n = 4;
    bool ok = n > 0;
    for (std::size_t k = 1; ok && k < n; ++k) ok = continuation(i + k);
    if (ok && n >= 3) {
      const unsigned char c1 = byte(i + 1);
      ok = !(c == 0xE0 && c1 < 0xA0) && !(c == 0xED && c1 > 0x9F) && !(c == 0xF0 && c1 < 0x90) && !(c == 0xF4 && c1 > 0x8F);
    }
    if (ok && c == 0xC2 && byte(i + 1) <= 0x9F) ok = false;  // U+0080..U+009F: the C1 controls (CSI among them)
    if (!ok) {
      escape(c);
      ++i;
      continue;
    }
    out.append(bytes.substr(i, n));
    i += n;
  }
  return out;
}

}  // namespace microrov::station
