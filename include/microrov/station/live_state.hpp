// The bridge between the station's loop and the dashboard's HTTP thread: the loop publishes a
// JSON snapshot (vehicle, link, the last 60 s of telemetry, mission, events) and runs the
// commands the dashboard queued; the HTTP thread reads the snapshot and queues commands. All
// locking is here.
#pragma once

#include <array>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace microrov::station {

class Station;

struct MissionStatus {
  std::string name;
  std::string state = "idle";  // idle, running, completed, failed, stopped
  std::size_t step = 0, steps = 0;
  std::string message;
};

class LiveState {
 public:
  explicit LiveState(double window_s = 60.0) : window_s_(window_s) {}

  // ---- the station's loop ----
  // Appends a telemetry point when the vehicle sent a new LOCAL_POSITION_NED, and rebuilds the
  // snapshot at most every 100 ms of link time.
  void update(const Station& st, const MissionStatus& mission, const std::vector<std::string>& new_events);
  std::vector<nlohmann::json> take_commands();

  // ---- the HTTP thread ----
  nlohmann::json snapshot() const;
  // Checks the request's shape and queues it; the reply says whether it was queued.
  nlohmann::json queue_command(const nlohmann::json& request);

 private:
  nlohmann::json build(const Station& st, const MissionStatus& mission) const;

  mutable std::mutex m_;
  nlohmann::json snapshot_ = nlohmann::json::object();
  std::deque<nlohmann::json> commands_;
  // Series (loop thread only until copied into the snapshot).
  double window_s_;
  // 60 s at 10 Hz five times over: a vehicle that floods LOCAL_POSITION_NED cannot grow it further.
  static constexpr std::size_t max_series_rows = 3000;
  // t, depth, depth_sp, yaw, yaw_sp, u_heave, u_yaw, turbidity, north, east
  using Row = std::array<double, 10>;
  std::deque<Row> series_;
  std::deque<std::string> events_;
  double last_t_ = -1.0, last_build_ = -1.0;
};

// Runs one queued dashboard command on the station without waiting for the vehicle (the loop
// must not block); "mission" commands are left to the caller. Returns a short description.
std::string apply_command(Station& st, const nlohmann::json& c);

}  // namespace microrov::station
