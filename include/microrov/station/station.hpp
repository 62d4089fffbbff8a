// The ground station's side of the link: heartbeats at 1 Hz, the vehicle's state as its
// telemetry reports it, link statistics, commands and parameters with their confirmations, and
// the telemetry log. One object per vehicle, driven by step() (or the run_* helpers, which also
// pace a simulated vehicle to real time when asked).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "microrov/link/link.hpp"
#include "microrov/link/link_stats.hpp"
#include "microrov/station/dead_reckoning.hpp"
#include "microrov/station/transport.hpp"
#include "microrov/vehicle/config.hpp"

namespace microrov::station {

class TelemetryLog;

struct StationOptions {
  std::uint8_t sysid = 255;  // MAVLink's ground-station convention
  std::uint8_t compid = 190;  // MAV_COMP_ID_MISSIONPLANNER
  double heartbeat_period_s = 1.0;
  double link_timeout_s = 3.0;  // no vehicle HEARTBEAT this long: the link is lost
  double step_s = 0.01;         // the station's loop period
  double speed = 0.0;           // simulated links: 1 = real time, 0 = as fast as the host allows
  vehicle::VehicleParams model = vehicle::default_params();  // the dead reckoning's surge model
};

// The turbidity reading at a LOCAL_POSITION_NED: a number, the sensor at a rail (flags bit 10),
// no reading since the previous one, or the output below the sensor's zero (bit 11); the vehicle
// withholds the number at a rail and below zero. Logged as 0, 1, 2, 3.
enum class TurbidityStatus { ok = 0, rail = 1, none = 2, below_zero = 3 };

struct PlanarTrack {
  double north_m = 0.0, east_m = 0.0, speed_m_s = 0.0;
};

// The vehicle as its telemetry describes it: the latest of each message.
struct VehicleState {
  std::optional<link::Heartbeat> heartbeat;
  std::uint64_t heartbeats = 0;         // HEARTBEATs received
  std::optional<link::Attitude> attitude;
  std::optional<link::LocalPositionNed> position;
  std::optional<link::ServoOutputRaw> servo;
  std::map<std::string, float> named;   // NAMED_VALUE_FLOAT by name
  std::map<std::string, float> params;  // PARAM_VALUE by id
  std::uint16_t param_count = 0;        // as the vehicle reports it
  std::optional<link::CommandAck> ack;  // the latest COMMAND_ACK
  std::vector<std::string> statustext;
  // Updated with each LOCAL_POSITION_NED: the turbidity that came since the previous one (none
  // when the vehicle sent none: a rail, a sensor not fitted), and the dead-reckoned track (once
  // SERVO_OUTPUT_RAW has shown the thrusters).
  std::optional<float> turbidity_ntu;
  TurbidityStatus turbidity_status = TurbidityStatus::none;
  std::optional<PlanarTrack> track;
  bool armed() const { return heartbeat && heartbeat->armed(); }
  std::optional<link::Mode> mode() const;
};

struct LinkReport {
  std::uint64_t frames = 0;         // accepted from the vehicle
  std::uint64_t lost = 0;           // missing by the vehicle's sequence numbers
  std::uint64_t crc_errors = 0;
  std::uint64_t bytes_dropped = 0;  // noise, bad frames, unknown ids
  std::uint64_t sent = 0;           // frames the station sent
  double latency_mean_ms = 0.0;     // request -> reply (COMMAND_ACK, PARAM_VALUE), link time
  double latency_max_ms = 0.0;
  std::uint64_t latency_samples = 0;
  int link_losses = 0;
  bool connected = false;           // a vehicle HEARTBEAT within link_timeout_s
};

class Station {
 public:
  explicit Station(Transport& t, StationOptions opt = {});
  ~Station();

  // One loop period: heartbeat when due, the link's bytes, the link watch, the log.
  void step();
  void run_for(double seconds);
  // Steps until done() or timeout (link time); returns done().
  bool run_until(const std::function<bool()>& done, double timeout_s);
  double now() const { return t_.now_s(); }

  // ---- commands (sent now; the confirming helpers wait for the vehicle's answer) ----
  // The GCS HEARTBEAT, now; step() sends the next one heartbeat_period_s after the last.
  void heartbeat();
  void command(std::uint16_t cmd, float p1 = 0, float p2 = 0, float p3 = 0, float p4 = 0);
  void request_arm(bool on) { command(link::mav_cmd_component_arm_disarm, on ? 1.0f : 0.0f); }
  void request_mode(link::Mode m) { command(link::mav_cmd_do_set_mode, 1.0f, static_cast<float>(m)); }
  void setpoint(float depth_m, float yaw_rad);
  // MANUAL_CONTROL: x forward (surge), r clockwise, +-1000; z 0..1000 with 500 neutral, up
  // positive. In the hold modes the vehicle closes heave and yaw itself and uses only x.
  void manual_control(std::int16_t x, std::int16_t z = 500, std::int16_t r = 0);
  void param_set(const std::string& id, float value);
  void param_request(const std::string& id);
  void param_request_list();
  // COMMAND_LONG until its COMMAND_ACK (3 tries, 1 s each): the MAV_RESULT, or none.
  std::optional<std::uint8_t> command_ack(std::uint16_t cmd, float p1 = 0, float p2 = 0, float p3 = 0, float p4 = 0);
  bool arm(bool on) { return command_ack(link::mav_cmd_component_arm_disarm, on ? 1.0f : 0.0f) == link::mav_result_accepted; }
  bool set_mode(link::Mode m);
  // PARAM_SET until the PARAM_VALUE echo (3 tries): true when the vehicle kept this value, the
  // float32 nearest it. A value no float32 holds (1e39) is refused before sending:
  // std::invalid_argument naming the parameter.
  bool apply_param(const std::string& id, double value);
  // Every parameter: PARAM_REQUEST_LIST, then PARAM_REQUEST_READ for any missed. True when all
  // of param_count arrived.
  bool read_all_params(double timeout_s = 10.0);
  // read_all_params(), then the values as a JSON object written to path (atomically); the
  // number saved, or none when not every parameter came back.
  std::optional<std::size_t> save_params(const std::string& path);

  // Sends nothing (no heartbeats, no commands) for the next `seconds` of link time: a station
  // that hangs, for the failsafe tests.
  void go_silent(double seconds) { silent_until_ = now() + seconds; }

  void set_log(TelemetryLog* log) { log_ = log; }
  // An event in the log's sidecar (a mission's legs and levels), at the link time now.
  void annotate(const std::string& what);
  const VehicleState& vehicle() const { return v_; }
  VehicleState& vehicle() { return v_; }
  LinkReport link() const;
  Transport& transport() { return t_; }
  const Transport& transport() const { return t_; }
  // Events since the last call (each also in the log): "link up", "link lost", "link back",
  // "vehicle: <STATUSTEXT>", "turbidity sensor at a rail" / "below its zero" / "back".
  std::vector<std::string> take_events();
  // Extra sink for every frame the vehicle sends, e.g. the UDP relay.
  void set_forward(std::function<void(const std::uint8_t*, std::size_t)> f) { forward_ = std::move(f); }
  // Bytes to send from another MAVLink tool (the UDP relay's return path).
  void send_raw(const std::uint8_t* data, std::size_t n);
  // Called at the end of every step (the relay's return path, the dashboard's queue). It may
  // send (command, setpoint, param_set, send_raw) but not wait: no run_*, no confirming helper.
  void set_on_step(std::function<void()> f) { on_step_ = std::move(f); }

 private:
  template <typename Msg>
  void send(const Msg& m);
  void on_frame(const link::Frame& f);
  void on_position();  // turbidity status and dead reckoning at each LOCAL_POSITION_NED
  void event(const std::string& what);  // for take_events() and the log
  void pace();
  void note_request(const std::string& key);
  void note_reply(const std::string& key);

  Transport& t_;
  StationOptions opt_;
  link::Sender sender_;
  link::Decoder decoder_;
  link::LinkStats<4> stats_;
  VehicleState v_;
  TelemetryLog* log_ = nullptr;
  std::function<void(const std::uint8_t*, std::size_t)> forward_;
  std::function<void()> on_step_;
  std::vector<std::string> events_;
  std::map<std::uint16_t, std::uint8_t> last_ack_;  // command -> MAV_RESULT
  std::map<std::string, double> pending_;  // "cmd 400", "param HV_KP" -> time sent
  double next_heartbeat_ = 0.0;
  double last_vehicle_heartbeat_ = -1e9;
  double silent_until_ = -1.0;
  bool connected_ = false;
  int link_losses_ = 0;
  std::uint64_t sent_ = 0;
  double latency_sum_ms_ = 0.0, latency_max_ms_ = 0.0;
  std::uint64_t latency_n_ = 0;
  double pace_wall0_ = -1.0, pace_link0_ = 0.0;
  DeadReckoning dr_;
  bool turbidity_since_position_ = false;
};

}  // namespace microrov::station
