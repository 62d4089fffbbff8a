// libFuzzer entry point for the decoder (built with clang only, see CMakeLists.txt). Whatever the
// input, the decoder must not read or write out of bounds, every frame it hands over must be
// well formed, no longer than its message and carry a correct CRC, and every byte must be
// accounted for; fed with times, a gap empties its buffer.
#include <cstddef>
#include <cstdint>

#include "microrov/link/link.hpp"

namespace {

namespace link = microrov::link;

// timed: each byte 0x00 in the input comes 60 ms after the byte before it (a gap), the others
// in the same millisecond.
template <typename Decoder>
void run(const uint8_t* data, size_t size, bool timed) {
  Decoder d;
  size_t in_frames = 0;
  auto check = [&](const link::Frame& f) {
    const unsigned expected = link::header_len + f.payload_len() + link::checksum_len +
                              (f.is_signed() ? link::signature_len : 0u);
    if (f.data[0] != link::stx || f.size != expected) __builtin_trap();
    const int16_t extra = link::crc_extra_of(f.msgid());
    if (extra < 0 || f.payload_len() > link::message_check_of(f.msgid()).max_length) __builtin_trap();
    const uint16_t crc = link::crc_accumulate(static_cast<uint8_t>(extra),
                                              link::crc_calculate(f.data + 1, link::header_len - 1u + f.payload_len()));
    const uint8_t* c = f.data + link::header_len + f.payload_len();
    if (c[0] != static_cast<uint8_t>(crc) || c[1] != static_cast<uint8_t>(crc >> 8)) __builtin_trap();
    in_frames += f.size;
    // Unpacking any payload length must stay in bounds.
    link::Statustext t;
    t.unpack(f.payload(), f.payload_len());
    link::SetPositionTargetLocalNed p;
    p.unpack(f.payload(), f.payload_len());
  };
  if (!timed) {
    d.push(data, size, check);
  } else {
    uint32_t now = 0xFFFFFF00u;  // the clock wraps within a long input
    for (size_t i = 0; i < size; ++i) {
      if (data[i] == 0) {
        now += 60;
        d.expire(now, check);
        if (d.buffered() != 0) __builtin_trap();
      }
      d.push(data[i], now, check);
    }
  }
  if (in_frames + d.stats().bytes_dropped + d.buffered() != size) __builtin_trap();
}

void run_all(const uint8_t* data, size_t size) {
  for (int timed = 0; timed < 2; ++timed) {
    run<link::Decoder>(data, size, timed != 0);
    run<link::BasicDecoder<64>>(data, size, timed != 0);  // the vehicle-sized buffer rejects long frames
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  run_all(data, size);
  return 0;
}
