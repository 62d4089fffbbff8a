// A vehicle that says what a test tells it to (frames or raw bytes in `pending`), on a link clock
// that moves by the station's step; what the station sends is ignored.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "microrov/link/frame.hpp"
#include "microrov/station/transport.hpp"

namespace microrov::station {

struct ScriptedVehicle final : Transport {
  link::Sender vehicle{1, 1};
  std::vector<std::uint8_t> pending;
  double t = 0.0;
  template <typename Msg>
  void say(const Msg& m) {
    std::uint8_t buf[link::frame_capacity<Msg>()];
    const std::uint16_t n = vehicle.encode(buf, m);
    pending.insert(pending.end(), buf, buf + n);
  }
  void send(const std::uint8_t*, std::size_t) override {}
  std::vector<std::uint8_t> advance(double dt) override {
    t += dt;
    std::vector<std::uint8_t> out;
    out.swap(pending);
    return out;
  }
  double now_s() const override { return t; }
  bool real_time() const override { return false; }
  std::string describe() const override { return "scripted"; }
};

}  // namespace microrov::station
