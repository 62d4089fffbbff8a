// MAVLink v2 framing and the encoder. Freestanding C++14: no STL, heap or exceptions.
//
//   STX 0xFD | len | incompat_flags | compat_flags | seq | sysid | compid | msgid (3 bytes, LE)
//   | payload (len bytes) | CRC-16/MCRF4XX (LE) | [signature, 13 bytes, if incompat bit 0]
//
// The CRC runs over len..payload and then the message's CRC_EXTRA byte (a hash of its
// definition, never sent), so peers with different definitions reject each other's frames.
// The encoder sends trailing zero bytes of the payload not at all (keeping at least one); the
// receiver zero-extends. It never signs.
#ifndef MICROROV_LINK_FRAME_HPP
#define MICROROV_LINK_FRAME_HPP

#include <stddef.h>
#include <stdint.h>

#include "microrov/link/crc.hpp"
#include "microrov/link/wire.hpp"

namespace microrov {
namespace link {

constexpr uint8_t stx = 0xFD;
constexpr uint8_t header_len = 10;     // STX through msgid
constexpr uint8_t checksum_len = 2;
constexpr uint8_t signature_len = 13;  // link id, 48-bit timestamp, 48-bit signature
constexpr uint8_t incompat_signed = 0x01;
constexpr uint16_t max_payload_len = 255;
constexpr uint16_t max_frame_len = header_len + max_payload_len + checksum_len + signature_len;  // 280

// A complete frame as received or sent, read in place (nothing is copied).
struct Frame {
  const uint8_t* data;  // from STX, signature included
  uint16_t size;

  uint8_t payload_len() const { return data[1]; }
  uint8_t incompat_flags() const { return data[2]; }
  uint8_t compat_flags() const { return data[3]; }
  uint8_t seq() const { return data[4]; }
  uint8_t sysid() const { return data[5]; }
  uint8_t compid() const { return data[6]; }
  uint32_t msgid() const {
    return static_cast<uint32_t>(data[7]) | (static_cast<uint32_t>(data[8]) << 8) |
           (static_cast<uint32_t>(data[9]) << 16);
  }
  const uint8_t* payload() const { return data + header_len; }
  bool is_signed() const { return (data[2] & incompat_signed) != 0; }
  const uint8_t* signature() const { return is_signed() ? data + header_len + data[1] + checksum_len : nullptr; }
};

// The v2 rule: trailing zero bytes are not sent, but at least one byte is.
inline uint8_t truncated_length(const uint8_t* payload, uint8_t len) {
  while (len > 1 && payload[len - 1] == 0) --len;
  return len;
}

// Completes a frame whose payload (full length) already sits at out + header_len: truncates it,
// writes the header and the checksum. Returns the frame size.
inline uint16_t finish_frame(uint8_t* out, uint32_t msgid, uint8_t crc_extra, uint8_t payload_len, uint8_t seq,
                             uint8_t sysid, uint8_t compid) {
  const uint8_t len = truncated_length(out + header_len, payload_len);
  out[0] = stx;
  out[1] = len;
  out[2] = 0;
  out[3] = 0;
  out[4] = seq;
  out[5] = sysid;
  out[6] = compid;
  out[7] = static_cast<uint8_t>(msgid);
  out[8] = static_cast<uint8_t>(msgid >> 8);
  out[9] = static_cast<uint8_t>(msgid >> 16);
  const uint16_t end = static_cast<uint16_t>(header_len + len);
  put_u16(out + end, crc_accumulate(crc_extra, crc_calculate(out + 1, end - 1u)));
  return static_cast<uint16_t>(end + checksum_len);
}

// For messages this library does not model: out needs header_len + len + checksum_len bytes.
inline uint16_t encode_raw(uint8_t* out, uint32_t msgid, uint8_t crc_extra, const uint8_t* payload, uint8_t len,
                           uint8_t seq, uint8_t sysid, uint8_t compid) {
  for (uint8_t i = 0; i < len; ++i) out[header_len + i] = payload[i];
  return finish_frame(out, msgid, crc_extra, len, seq, sysid, compid);
}

// Bytes the encoder may write for Msg (the frame is often shorter after truncation).
template <typename Msg>
constexpr uint16_t frame_capacity() {
  return header_len + Msg::length + checksum_len;
}

template <typename Msg>
inline uint16_t encode(uint8_t* out, const Msg& msg, uint8_t seq, uint8_t sysid, uint8_t compid) {
  msg.pack(out + header_len);
  return finish_frame(out, Msg::id, Msg::crc_extra, Msg::length, seq, sysid, compid);
}

// Unpacks f into out when it carries Msg; short payloads are zero-extended, extra bytes (newer
// extension fields) ignored.
template <typename Msg>
inline bool decode(const Frame& f, Msg& out) {
  if (f.msgid() != Msg::id) return false;
  out.unpack(f.payload(), f.payload_len());
  return true;
}

// One MAVLink component's transmit side: its address and the sequence number, which increments
// (mod 256) with every frame so receivers can count losses.
class Sender {
 public:
  Sender(uint8_t sysid, uint8_t compid) : sysid_(sysid), compid_(compid) {}

  // out needs frame_capacity<Msg>() bytes; returns the frame size.
  template <typename Msg>
  uint16_t encode(uint8_t* out, const Msg& msg) {
    return link::encode(out, msg, seq_++, sysid_, compid_);
  }
  uint16_t encode_raw(uint8_t* out, uint32_t msgid, uint8_t crc_extra, const uint8_t* payload, uint8_t len) {
    return link::encode_raw(out, msgid, crc_extra, payload, len, seq_++, sysid_, compid_);
  }

  uint8_t sysid() const { return sysid_; }
  uint8_t compid() const { return compid_; }
  uint8_t next_seq() const { return seq_; }

 private:
  uint8_t sysid_;
  uint8_t compid_;
  uint8_t seq_ = 0;
};

}  // namespace link
}  // namespace microrov

#endif
