// Helpers shared by the link tests: frames as vectors, a collecting frame handler.
#ifndef MICROROV_TESTS_LINK_SUPPORT_HPP
#define MICROROV_TESTS_LINK_SUPPORT_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "microrov/link/link.hpp"

namespace link_test {

using Bytes = std::vector<uint8_t>;

template <std::size_t N>
Bytes bytes(const uint8_t (&a)[N]) {
  return Bytes(a, a + N);
}

template <typename Msg>
Bytes frame_of(const Msg& m, uint8_t seq = 0, uint8_t sysid = 1, uint8_t compid = 1) {
  Bytes out(microrov::link::frame_capacity<Msg>());
  out.resize(microrov::link::encode(out.data(), m, seq, sysid, compid));
  return out;
}

inline Bytes raw_frame(uint32_t msgid, uint8_t crc_extra, const Bytes& payload, uint8_t seq = 0) {
  Bytes out(microrov::link::header_len + payload.size() + microrov::link::checksum_len);
  out.resize(microrov::link::encode_raw(out.data(), msgid, crc_extra, payload.data(),
                                        static_cast<uint8_t>(payload.size()), seq, 1, 1));
  return out;
}

// Records every frame the decoder hands over, as bytes.
struct Collector {
  std::vector<Bytes> frames;
  void operator()(const microrov::link::Frame& f) { frames.emplace_back(f.data, f.data + f.size); }
};

template <typename Decoder>
std::vector<Bytes> decode_all(Decoder& d, const Bytes& stream) {
  Collector c;
  d.push(stream.data(), stream.size(), c);
  return c.frames;
}

inline void append(Bytes& to, const Bytes& from) { to.insert(to.end(), from.begin(), from.end()); }

inline microrov::link::Frame view(const Bytes& b) { return {b.data(), static_cast<uint16_t>(b.size())}; }

}  // namespace link_test

#endif
