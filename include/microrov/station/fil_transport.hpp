// The vehicle's firmware in the emulator (fil::Rig) at the other end of the tether: the bytes go
// through the emulated UART, and each advance steps MCU and simulator in lock-step.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "microrov/station/transport.hpp"

namespace microrov::station {

struct FilTransportOptions {
  std::string elf;  // empty: the firmware this build produced
  std::uint64_t seed = 1;
  double start_depth_m = 0.5;
  double start_yaw_rad = 0.0;
};

class FilTransport final : public Transport {
 public:
  // Throws std::runtime_error naming the ELF when it cannot be loaded.
  explicit FilTransport(const FilTransportOptions& opt);
  ~FilTransport() override;

  void send(const std::uint8_t* data, std::size_t n) override;
  std::vector<std::uint8_t> advance(double dt_s) override;
  double now_s() const override;
  bool real_time() const override { return false; }
  std::string describe() const override;
  std::optional<vehicle::Truth> truth() const override;
  // Emulator health for the station's report.
  int resets() const;
  double emulated_s_per_wall_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace microrov::station
