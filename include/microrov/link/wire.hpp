// Payload byte order for MAVLink: little-endian integers, IEEE-754 binary32 floats copied bit for
// bit, char[N] texts NUL-padded (not NUL-terminated when they fill N). Freestanding C++14.
//
// Reading goes through PayloadReader, which returns zeros past the received length: MAVLink v2
// senders drop trailing zero bytes, and the receiver puts them back.
#ifndef MICROROV_LINK_WIRE_HPP
#define MICROROV_LINK_WIRE_HPP

#include <stddef.h>
#include <stdint.h>

namespace microrov {
namespace link {

// Holds on the ATmega328P too: avr-gcc's float (and double) is IEEE binary32.
static_assert(sizeof(float) == 4, "MAVLink floats are IEEE-754 binary32");

// Bit copies; __builtin_memcpy of 4 bytes compiles to moves and needs no <cstring>.
inline uint32_t float_bits(float f) {
  uint32_t u;
  __builtin_memcpy(&u, &f, sizeof u);
  return u;
}
inline float bits_float(uint32_t u) {
  float f;
  __builtin_memcpy(&f, &u, sizeof f);
  return f;
}

inline void put_u8(uint8_t* p, uint8_t v) { p[0] = v; }
inline void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
inline void put_u32(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
  p[2] = static_cast<uint8_t>(v >> 16);
  p[3] = static_cast<uint8_t>(v >> 24);
}
inline void put_i16(uint8_t* p, int16_t v) { put_u16(p, static_cast<uint16_t>(v)); }
inline void put_i32(uint8_t* p, int32_t v) { put_u32(p, static_cast<uint32_t>(v)); }
inline void put_float(uint8_t* p, float v) { put_u32(p, float_bits(v)); }
template <size_t N>
inline void put_text(uint8_t* p, const char (&s)[N]) {
  for (size_t i = 0; i < N; ++i) p[i] = static_cast<uint8_t>(s[i]);
}

// Reads fields from a received payload of `len` bytes; bytes at or past len read as zero.
class PayloadReader {
 public:
  PayloadReader(const uint8_t* payload, unsigned len) : p_(payload), len_(len) {}

  uint8_t u8(unsigned at) const { return at < len_ ? p_[at] : uint8_t(0); }
  uint16_t u16(unsigned at) const { return static_cast<uint16_t>(u8(at) | (static_cast<uint16_t>(u8(at + 1)) << 8)); }
  uint32_t u32(unsigned at) const {
    return static_cast<uint32_t>(u16(at)) | (static_cast<uint32_t>(u16(at + 2)) << 16);
  }
  int16_t i16(unsigned at) const { return static_cast<int16_t>(u16(at)); }
  int32_t i32(unsigned at) const { return static_cast<int32_t>(u32(at)); }
  float f32(unsigned at) const { return bits_float(u32(at)); }
  template <size_t N>
  void text(unsigned at, char (&dst)[N]) const {
    for (size_t i = 0; i < N; ++i) dst[i] = static_cast<char>(u8(at + static_cast<unsigned>(i)));
  }

 private:
  const uint8_t* p_;
  unsigned len_;
};

// How a message field of type T goes on the wire: size (bytes), element_size (for arrays, the
// element's: MAVLink's wire order sorts by it), put(p, v) and get(reader, at, v). Only the field
// types of the messages here are defined; another (e.g. double, which the AVR makes 4 bytes)
// does not compile. put and get are forced inline: under the firmware's -finline-limit=3 the
// getters would otherwise stay calls, not the loads of a hand-written unpack().
template <typename T>
struct WireField;
template <typename T, uint8_t Size, void (*Put)(uint8_t*, T), T (PayloadReader::*Get)(unsigned) const>
struct WireScalar {
  static constexpr uint8_t size = Size;
  static constexpr uint8_t element_size = Size;
  __attribute__((always_inline)) static void put(uint8_t* p, T v) { Put(p, v); }
  __attribute__((always_inline)) static void get(const PayloadReader& r, unsigned at, T& v) { v = (r.*Get)(at); }
};
template <> struct WireField<uint8_t> : WireScalar<uint8_t, 1, put_u8, &PayloadReader::u8> {};
template <> struct WireField<uint16_t> : WireScalar<uint16_t, 2, put_u16, &PayloadReader::u16> {};
template <> struct WireField<int16_t> : WireScalar<int16_t, 2, put_i16, &PayloadReader::i16> {};
template <> struct WireField<uint32_t> : WireScalar<uint32_t, 4, put_u32, &PayloadReader::u32> {};
template <> struct WireField<int32_t> : WireScalar<int32_t, 4, put_i32, &PayloadReader::i32> {};
template <> struct WireField<float> : WireScalar<float, 4, put_float, &PayloadReader::f32> {};
// Arrays: the elements one after the other (paramN, servoN_raw).
template <typename T, size_t N>
struct WireField<T[N]> {
  static_assert(N * WireField<T>::size <= 255, "fits a payload");
  static constexpr uint8_t element_size = WireField<T>::size;
  static constexpr uint8_t size = static_cast<uint8_t>(N * element_size);
  __attribute__((always_inline)) static void put(uint8_t* p, const T (&v)[N]) {
    for (uint8_t i = 0; i < N; ++i) WireField<T>::put(p + element_size * i, v[i]);
  }
  __attribute__((always_inline)) static void get(const PayloadReader& r, unsigned at, T (&v)[N]) {
    for (uint8_t i = 0; i < N; ++i) WireField<T>::get(r, at + element_size * i, v[i]);
  }
};
// Texts: char[N] (see set_text and the others below).
template <size_t N>
struct WireField<char[N]> {
  static_assert(N <= 255, "fits a payload");
  static constexpr uint8_t element_size = 1;
  static constexpr uint8_t size = static_cast<uint8_t>(N);
  __attribute__((always_inline)) static void put(uint8_t* p, const char (&s)[N]) { put_text(p, s); }
  __attribute__((always_inline)) static void get(const PayloadReader& r, unsigned at, char (&s)[N]) { r.text(at, s); }
};

// char[N] fields (param ids, names, status text). A text of exactly N characters has no NUL.

// Copies src (NUL-terminated, may be null) and pads with NULs; longer texts are cut at N.
template <size_t N>
inline void set_text(char (&dst)[N], const char* src) {
  size_t i = 0;
  if (src != nullptr)
    for (; i < N && src[i] != '\0'; ++i) dst[i] = src[i];
  for (; i < N; ++i) dst[i] = '\0';
}

template <size_t N>
inline size_t text_length(const char (&s)[N]) {
  size_t i = 0;
  while (i < N && s[i] != '\0') ++i;
  return i;
}

// True when s holds exactly the NUL-terminated `other` (so "DEPTH_KP" != "DEPTH_KP_X").
template <size_t N>
inline bool text_equals(const char (&s)[N], const char* other) {
  size_t i = 0;
  for (; i < N && s[i] != '\0'; ++i)
    if (other[i] != s[i]) return false;  // also stops at other's NUL: never reads past it
  return other[i] == '\0';
}

// NUL-terminated copy into out[0..cap) (cap >= 1), cut to fit; returns the length copied.
template <size_t N>
inline size_t copy_text(char* out, size_t cap, const char (&s)[N]) {
  size_t n = text_length(s);
  if (n > cap - 1) n = cap - 1;
  for (size_t i = 0; i < n; ++i) out[i] = s[i];
  out[n] = '\0';
  return n;
}

}  // namespace link
}  // namespace microrov

#endif
