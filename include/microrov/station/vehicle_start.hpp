// Where a simulated vehicle (SimTransport, FilTransport) is when the link opens: floating still
// at a depth and heading, with the seed of its sensor noise and of its water.
#pragma once

#include <cstdint>

namespace microrov::station {

struct VehicleStart {
  std::uint64_t seed = 1;
  double depth_m = 0.5;
  double yaw_rad = 0.0;
};

}  // namespace microrov::station
