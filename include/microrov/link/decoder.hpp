// Byte-at-a-time MAVLink v2 receiver with one fixed buffer. Freestanding C++14.
//
// The buffer holds the candidate frame from its STX. A candidate is rejected when its incompat
// flags carry an unknown bit, its id is unknown (the CRC cannot be checked without CRC_EXTRA),
// its length byte claims more payload than its message has, it does not fit the buffer or its
// CRC fails; the decoder then drops its STX and parses the buffered bytes again from the next
// 0xFD. A frame cut short by a new frame, or one hidden behind noise that looked like a header,
// is therefore still found. Fed with the time of each byte, a candidate still incomplete after
// a gap of frame_gap_ms in the bytes is rejected in the same way (a sender writes a frame at
// once), so a corrupted length byte cannot hold the frames behind it for longer than the gap.
// Signed frames (incompat bit 0) are accepted with their 13 signature bytes skipped, not
// verified. Short payloads are zero-extended by the messages' unpack().
#ifndef MICROROV_LINK_DECODER_HPP
#define MICROROV_LINK_DECODER_HPP

#include <stddef.h>
#include <stdint.h>

#include "microrov/link/crc.hpp"
#include "microrov/link/frame.hpp"
#include "microrov/link/messages.hpp"

namespace microrov {
namespace link {

// CRC_EXTRA and longest payload of a message id; not known() when the id is not known.
using MessageLookup = MessageCheck (*)(uint32_t msgid);

// The longest silence inside a frame before its bytes are given up. A sender writes a frame at
// once: at 115200 baud its bytes follow each other every 87 us, and the longest frame takes
// 24 ms. A USB-serial adapter holds received bytes up to its latency timer (FTDI: 16 ms by
// default) and may split a frame across two USB transfers; the vehicle reads its receive ring
// once per main-loop pass (a few ms, a telemetry burst at most about 10 ms). 50 ms is three
// latency timers, and short enough that a heartbeat held behind a bad candidate still comes
// within the link timeout's slack (LINK_TMO_MS 2200 against 1 Hz heartbeats: 0.2 s after the
// second beat).
constexpr uint16_t frame_gap_ms = 50;

struct DecoderStats {
  uint32_t frames_ok = 0;
  uint32_t crc_errors = 0;
  uint32_t unknown_ids = 0;    // candidates with an id we cannot check, whether real frames or noise
  uint32_t length_errors = 0;  // candidates claiming a longer payload than their message has
  uint32_t gap_drops = 0;      // candidates still incomplete after a gap of frame_gap_ms
  uint32_t bytes_dropped = 0;  // bytes in no accepted frame: noise, rejected candidates, unknown ids
};

// Capacity bounds the frames accepted (header, payload, CRC and signature); the default takes
// any frame. A smaller one saves RAM on the vehicle at the price of rejecting longer frames.
template <uint16_t Capacity = max_frame_len>
class BasicDecoder {
  static_assert(Capacity > header_len + checksum_len && Capacity <= max_frame_len, "decoder capacity");

 public:
  explicit BasicDecoder(MessageLookup lookup = &message_check_of) : lookup_(lookup) {}

  // Feeds one byte. Calls on_frame(const Frame&) for each frame completed: usually none or one,
  // more when a rejected candidate had whole frames behind it. The Frame points into the buffer
  // and is valid during the call only; the handler must not push into this decoder.
  template <typename Handler>
  void push(uint8_t byte, Handler&& on_frame) {
    if (n_ == 0 && byte != stx) {
      ++stats_.bytes_dropped;
      return;
    }
    buf_[n_++] = byte;
    process(on_frame);
  }

  template <typename Handler>
  void push(const uint8_t* data, size_t n, Handler&& on_frame) {
    for (size_t i = 0; i < n; ++i) push(data[i], on_frame);
  }

  // The same with the time the byte arrived (ms, any origin, wrapping): a candidate older than
  // frame_gap_ms is given up (expire) before the byte is parsed. Feed a decoder always with
  // times or never.
  template <typename Handler>
  void push(uint8_t byte, uint32_t now_ms, Handler&& on_frame) {
    expire(now_ms, on_frame);
    last_ms_ = now_ms;
    push(byte, on_frame);
  }

  template <typename Handler>
  void push(const uint8_t* data, size_t n, uint32_t now_ms, Handler&& on_frame) {
    for (size_t i = 0; i < n; ++i) push(data[i], now_ms, on_frame);
  }

  // When no byte has come for more than frame_gap_ms, rejects the buffered candidate and parses
  // what followed it, handing over any whole frame there and giving up the rest (gap_drops).
  // Call it also when no byte arrives, so that a frame held behind a bad candidate is not kept
  // waiting for the next byte.
  template <typename Handler>
  void expire(uint32_t now_ms, Handler&& on_frame) {
    if (n_ == 0 || static_cast<uint32_t>(now_ms - last_ms_) <= frame_gap_ms) return;
    while (n_ > 0) {
      ++stats_.gap_drops;
      discard(1, true);
      process(on_frame);
    }
  }

  // Forgets a partial frame (e.g. after a link timeout); its bytes count as dropped.
  void reset() {
    stats_.bytes_dropped += n_;
    n_ = 0;
    size_ = 0;
    crc_ok_ = false;
  }

  const DecoderStats& stats() const { return stats_; }
  void clear_stats() { stats_ = DecoderStats{}; }
  uint16_t buffered() const { return n_; }

 private:
  enum class Step : uint8_t { need_more, reject, complete };

  template <typename Handler>
  void process(Handler& on_frame) {
    while (n_ > 0) {
      const Step s = step();
      if (s == Step::need_more) return;
      if (s == Step::complete) {
        ++stats_.frames_ok;
        const Frame f{buf_, size_};
        on_frame(f);
        discard(size_, false);
      } else {
        discard(1, true);
      }
    }
  }

  // Advances the checks as far as the buffered bytes allow; each runs once per candidate.
  Step step() {
    if (size_ == 0) {
      if (n_ > 2 && (buf_[2] & static_cast<uint8_t>(~incompat_signed)) != 0) return Step::reject;
      if (n_ < header_len) return Step::need_more;
      const uint32_t id = static_cast<uint32_t>(buf_[7]) | (static_cast<uint32_t>(buf_[8]) << 8) |
                          (static_cast<uint32_t>(buf_[9]) << 16);
      const MessageCheck check = lookup_(id);
      if (!check.known()) {
        ++stats_.unknown_ids;
        return Step::reject;
      }
      if (buf_[1] > check.max_length) {
        ++stats_.length_errors;
        return Step::reject;
      }
      const uint16_t size = static_cast<uint16_t>(header_len + buf_[1] + checksum_len +
                                                  ((buf_[2] & incompat_signed) != 0 ? signature_len : 0));
      if (size > Capacity) return Step::reject;
      size_ = size;
      crc_extra_ = check.crc_extra;
    }
    if (!crc_ok_) {
      const uint16_t end = static_cast<uint16_t>(header_len + buf_[1]);
      if (n_ < end + checksum_len) return Step::need_more;
      const uint16_t crc = crc_accumulate(crc_extra_, crc_calculate(buf_ + 1, end - 1u));
      if (buf_[end] != static_cast<uint8_t>(crc) || buf_[end + 1] != static_cast<uint8_t>(crc >> 8)) {
        ++stats_.crc_errors;
        return Step::reject;
      }
      crc_ok_ = true;
    }
    return n_ >= size_ ? Step::complete : Step::need_more;
  }

  // Removes the first `from` bytes (an accepted frame, or a rejected candidate's STX) and any
  // bytes up to the next STX; what is left moves to the front to be parsed again.
  void discard(uint16_t from, bool count_from) {
    uint16_t k = from;
    while (k < n_ && buf_[k] != stx) ++k;
    stats_.bytes_dropped += count_from ? k : static_cast<uint16_t>(k - from);
    for (uint16_t i = k; i < n_; ++i) buf_[i - k] = buf_[i];
    n_ = static_cast<uint16_t>(n_ - k);
    size_ = 0;
    crc_ok_ = false;
  }

  uint8_t buf_[Capacity];
  uint16_t n_ = 0;
  uint16_t size_ = 0;  // expected frame size, 0 until the header has been checked
  uint8_t crc_extra_ = 0;
  bool crc_ok_ = false;
  MessageLookup lookup_;
  uint32_t last_ms_ = 0;  // when the last byte came (timed pushes)
  DecoderStats stats_;
};

using Decoder = BasicDecoder<>;

}  // namespace link
}  // namespace microrov

#endif
