// |v|, sign transfer and a zero test by bit operations (GCC builtins, freestanding C++14): on
// the ATmega328P every float comparison is a library call, and these sit in the control step.
#ifndef MICROROV_CONTROL_FLOAT_OPS_HPP
#define MICROROV_CONTROL_FLOAT_OPS_HPP

namespace microrov {
namespace control {

inline float magnitude(float v) { return __builtin_fabsf(v); }
inline double magnitude(double v) { return __builtin_fabs(v); }
inline float with_sign_of(float m, float v) { return __builtin_copysignf(m, v); }
inline double with_sign_of(double m, double v) { return __builtin_copysign(m, v); }

// v == 0 of either sign; for float an integer test on the bits.
inline bool is_zero(float v) {
  __UINT32_TYPE__ b;
  __builtin_memcpy(&b, &v, sizeof b);
  return (b & 0x7FFFFFFFu) == 0;
}
inline bool is_zero(double v) { return v == 0.0; }

// a > b for b >= 0 (not NaN): IEEE floats of either sign order as their bits read as signed
// integers once one side is non-negative, so integer comparisons do; a NaN compares false, as
// with the float comparison (a NaN output stays NaN through the clamps).
inline bool greater_than_nonnegative(float a, float b) {
  __INT32_TYPE__ ia, ib;
  __builtin_memcpy(&ia, &a, sizeof ia);
  __builtin_memcpy(&ib, &b, sizeof ib);
  return ia > ib && ia <= 0x7F800000;  // above +inf's bits: a NaN
}
inline bool greater_than_nonnegative(double a, double b) { return a > b; }

// v > 0 and v < 0 (v not NaN) by the sign and magnitude bits.
inline bool is_positive(float v) {
  __INT32_TYPE__ b;
  __builtin_memcpy(&b, &v, sizeof b);
  return b > 0;
}
inline bool is_positive(double v) { return v > 0.0; }
inline bool is_negative(float v) { return __builtin_signbit(v) && !is_zero(v); }
inline bool is_negative(double v) { return v < 0.0; }

}  // namespace control
}  // namespace microrov

#endif
