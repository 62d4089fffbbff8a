// Files for the station tests: a fresh directory per test and the missions written into it.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace microrov::station {

// The tuned controller (`microrov reproduce`'s MPRL gains on the identified models, with the
// heave->yaw feed-forward) as a mission step.
inline const std::string tuned_gains = R"([[step]]
action = "gains"
heave = [750.85, 188.51]
yaw = [147.80, 46.61]
ff = -0.1016
)";

inline std::string temp_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("microrov-station-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

inline std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

inline std::string write_mission(const std::string& dir, const std::string& text) {
  return write_file(dir + "/mission.toml", text);
}

}  // namespace microrov::station
