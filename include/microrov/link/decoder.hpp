// Byte-at-a-time MAVLink v2 receiver with one fixed buffer. Freestanding C++14.
//
// The buffer holds the candidate frame from its STX. A candidate is rejected when its incompat
// flags carry an unknown bit, its id is unknown (the CRC cannot be checked without CRC_EXTRA),
// it does not fit the buffer or its CRC fails; the decoder then drops its STX and parses the
// buffered bytes again from the next 0xFD. A frame cut short by a new frame, or one hidden behind
// noise that looked like a header, is therefore still found. Signed frames (incompat bit 0) are
// accepted with their 13 signature bytes skipped, not verified. Short payloads are zero-extended
// by the messages' unpack().
#ifndef MICROROV_LINK_DECODER_HPP
#define MICROROV_LINK_DECODER_HPP

#include <stddef.h>
#include <stdint.h>

#include "microrov/link/crc.hpp"
#include "microrov/link/frame.hpp"
#include "microrov/link/messages.hpp"

namespace microrov {
namespace link {

// CRC_EXTRA of a message id, or a negative value when the id is not known.
using CrcExtraLookup = int16_t (*)(uint32_t msgid);

struct DecoderStats {
  uint32_t frames_ok = 0;
  uint32_t crc_errors = 0;
  uint32_t unknown_ids = 0;    // candidates with an id we cannot check, whether real frames or noise
  uint32_t bytes_dropped = 0;  // bytes in no accepted frame: noise, rejected candidates, unknown ids
};

// Capacity bounds the frames accepted (header, payload, CRC and signature); the default takes
// any frame. A smaller one saves RAM on the vehicle at the price of rejecting longer frames.
template <uint16_t Capacity = max_frame_len>
class BasicDecoder {
  static_assert(Capacity > header_len + checksum_len && Capacity <= max_frame_len, "decoder capacity");

 public:
  explicit BasicDecoder(CrcExtraLookup lookup = &crc_extra_of) : lookup_(lookup) {}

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
      const int16_t extra = lookup_(id);
      if (extra < 0) {
        ++stats_.unknown_ids;
        return Step::reject;
      }
      const uint16_t size = static_cast<uint16_t>(header_len + buf_[1] + checksum_len +
                                                  ((buf_[2] & incompat_signed) != 0 ? signature_len : 0));
      if (size > Capacity) return Step::reject;
      size_ = size;
      crc_extra_ = static_cast<uint8_t>(extra);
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
  CrcExtraLookup lookup_;
  DecoderStats stats_;
};

using Decoder = BasicDecoder<>;

}  // namespace link
}  // namespace microrov

#endif
