// Open-loop identification inputs generated on board from a seed, so that the station can
// regenerate the exact input from the seed and the parameters alone:
//   multistep: a new level every step_ticks, {-1, -1/2, 0, 1/2, 1} x amplitude, index
//              (x >> 24) * 5 / 256 of the next xorshift32 x (Marsaglia 2003; 13, 17, 5);
//   PRBS:      a maximum-length sequence of a 16-bit Galois LFSR (taps 0xB400, period 65535
//              clocks), +amplitude for a 1 bit and -amplitude for a 0, one bit per step_ticks.
#ifndef MICROROV_FW_EXPERIMENT_HPP
#define MICROROV_FW_EXPERIMENT_HPP

#include <stdint.h>

namespace microrov {
namespace fw {

inline uint32_t xorshift32(uint32_t& s) {
  s ^= s << 13;
  s ^= s >> 17;
  s ^= s << 5;
  return s;
}

inline uint8_t lfsr16_step(uint16_t& s) {
  const uint8_t out = static_cast<uint8_t>(s & 1u);
  s = static_cast<uint16_t>(s >> 1);
  if (out) s ^= 0xB400u;
  return out;
}

enum class Profile : uint8_t { multistep = 0, prbs = 1 };

class Experiment {
 public:
  void start(Profile p, float amplitude, uint16_t step_ticks, uint32_t duration_ticks, uint16_t seed) {
    profile_ = p;
    amp_ = amplitude;
    half_amp_ = 0.5f * amplitude;
    step_ticks_ = step_ticks == 0 ? 1 : step_ticks;
    remaining_ = duration_ticks;
    const uint16_t s = seed == 0 ? 1 : seed;  // both generators stick at zero
    xs_ = s;
    lfsr_ = s;
    hold_ = 0;
    level_ = 0.0f;
  }

  // The input for this tick; 0 once the duration has passed (done()).
  float next() {
    if (remaining_ == 0) return 0.0f;
    --remaining_;
    if (hold_ == 0) {
      hold_ = step_ticks_;
      if (profile_ == Profile::prbs) {
        level_ = lfsr16_step(lfsr_) ? amp_ : -amp_;
      } else {
        // The top byte scaled to 0..4 (no division on the AVR).
        const int8_t k = static_cast<int8_t>(((xorshift32(xs_) >> 24) * 5u >> 8) - 2);
        level_ = half_amp_ * static_cast<float>(k);
      }
    }
    --hold_;
    return level_;
  }

  bool done() const { return remaining_ == 0; }
  void stop() { remaining_ = 0; }

 private:
  Profile profile_ = Profile::multistep;
  float amp_ = 0.0f;
  float half_amp_ = 0.0f;
  float level_ = 0.0f;
  uint32_t remaining_ = 0;
  uint32_t xs_ = 0;  // set by start()
  uint16_t lfsr_ = 0;
  uint16_t step_ticks_ = 0;
  uint16_t hold_ = 0;
};

}  // namespace fw
}  // namespace microrov

#endif
