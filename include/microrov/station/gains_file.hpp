// The PI gains of one loop from a file: the JSON `microrov tune --json` prints (settings.axis,
// best.kp, best.ki) or the one `microrov design --json` prints (axis, gains.kp, gains.ki). Read
// by `microrov station --gains` and by a mission's `gains` step.
#pragma once

#include <string>
#include <vector>

namespace microrov::station {

struct GainsFile {
  std::string axis;    // "heave" or "yaw"
  double kp = 0.0, ki = 0.0;
  std::string source;  // "tune" or "design": the command that wrote the file
  // "FILE: ..." for gains that are usable but worth a look: a design that met no grid point of
  // its specs, a tune whose best lies on a bound of its search box.
  std::vector<std::string> warnings;
};

// Throws std::runtime_error "FILE: ..." for a file that cannot be read, is not JSON, or is
// neither form: the message names the key at fault and, for a missing key, the keys expected.
GainsFile load_gains_file(const std::string& path);

}  // namespace microrov::station
