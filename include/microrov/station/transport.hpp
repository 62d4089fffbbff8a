// Where the ground station's MAVLink bytes go: a serial port to the vehicle, the emulated
// firmware, or the native simulator. Each keeps its own clock: real time for a serial port,
// the simulated vehicle's time for the other two, so that a mission runs as fast as the host
// allows in tests and in real time when an operator watches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "microrov/vehicle/plant.hpp"

namespace microrov::station {

class Transport {
 public:
  virtual ~Transport() = default;

  // Never waits for the far end: what cannot be sent now is queued or, past the transport's
  // limit, dropped whole (a frame is never cut) and counted in bytes_unsent().
  virtual void send(const std::uint8_t* data, std::size_t n) = 0;
  virtual std::uint64_t bytes_unsent() const { return 0; }
  // Lets up to dt_s seconds of the link's time pass and returns the bytes received meanwhile.
  // A serial port waits for them (at most dt_s); a simulated vehicle is stepped by dt_s.
  virtual std::vector<std::uint8_t> advance(double dt_s) = 0;
  // Seconds on the link's clock since the transport was opened.
  virtual double now_s() const = 0;
  // True when now_s() is wall-clock time (a real vehicle): nothing to pace.
  virtual bool real_time() const = 0;
  // False while the link is down (a serial port that vanished and is being reopened).
  virtual bool open() const { return true; }
  virtual std::string describe() const = 0;
  // The simulated vehicle's true state, for the log's truth columns; none for a real one.
  virtual std::optional<vehicle::Truth> truth() const { return std::nullopt; }
  // The simulated water's turbidity at the vehicle's true position, NTU; none for a real one.
  virtual std::optional<double> true_turbidity_ntu() const { return std::nullopt; }
};

}  // namespace microrov::station
