// The ground station's side of the link: heartbeats at 1 Hz, the vehicle's state as its
// telemetry reports it, link statistics, commands and parameters with their confirmations, and
// the telemetry log. One object per vehicle, driven by step() (or the run_* helpers, which also
// pace a simulated vehicle to real time when asked).
#pragma once

#include <atomic>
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
  std::vector<std::string> statustext;  // printable (vehicle_text.hpp); the latest max_statustexts to twice as many
  // Updated with each LOCAL_POSITION_NED: the turbidity that came since the previous one (none
  // when the vehicle sent none: a rail, a sensor not fitted), and the dead-reckoned track (once
  // SERVO_OUTPUT_RAW has shown the thrusters).
  std::optional<float> turbidity_ntu;
  TurbidityStatus turbidity_status = TurbidityStatus::none;
  std::optional<PlanarTrack> track;
  bool armed() const { return heartbeat && heartbeat->armed(); }
  // The status bits of the "flags" named value (vehicle_flags.hpp); 0 while none came or when
  // it is not a whole number of 0 .. 2^24 (a float holds those exactly).
  unsigned flags() const;
  std::optional<link::Mode> mode() const;
};

// What a station keeps of what the vehicle (or the dashboard) sends, whatever it sends: enough
// for any real vehicle many times over, and a bound on memory and on the log's sidecar for a
// hostile or broken one. What goes over is dropped and counted (StationDrops); the tlog still
// has every frame.
constexpr std::size_t max_event_chars = 240;      // longer event texts are cut, with a marker
constexpr std::size_t max_logged_events = 10000;  // events in the log's sidecar per run
constexpr std::size_t max_pending_events = 1000;  // events waiting for take_events()
constexpr std::size_t max_statustexts = 1000;     // VehicleState::statustext keeps the latest 1x to 2x this
constexpr std::size_t max_named_values = 64;      // distinct NAMED_VALUE_FLOAT names
constexpr std::size_t max_params = 1024;          // distinct parameter ids

struct StationDrops {
  std::uint64_t events_cut = 0;        // event texts cut at max_event_chars
  std::uint64_t events_unlogged = 0;   // events past max_logged_events, not in the sidecar
  std::uint64_t events_untaken = 0;    // events dropped while nobody called take_events()
  std::uint64_t statustexts = 0;       // old STATUSTEXTs dropped from VehicleState::statustext
  std::uint64_t named_values = 0;      // NAMED_VALUE_FLOATs with a name past max_named_values
  std::uint64_t params = 0;            // PARAM_VALUEs with an id past max_params
  std::uint64_t total() const { return events_cut + events_unlogged + events_untaken + statustexts + named_values + params; }
};

struct LinkReport {
  std::uint64_t frames = 0;         // accepted from the vehicle
  std::uint64_t lost = 0;           // missing by the vehicle's sequence numbers
  std::uint64_t crc_errors = 0;
  std::uint64_t bytes_dropped = 0;  // noise, bad frames, unknown ids
  std::uint64_t sent = 0;           // frames the station sent
  std::uint64_t bytes_unsent = 0;   // dropped because the link had no room (Transport::bytes_unsent)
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
  // An event in the log's sidecar (a mission's legs and levels, the dashboard's commands), at
  // the link time now; cut at max_event_chars, and at most max_logged_events per run.
  void annotate(const std::string& what);
  const VehicleState& vehicle() const { return v_; }
  VehicleState& vehicle() { return v_; }
  LinkReport link() const;
  const StationDrops& drops() const { return drops_; }
  // While *flag is true, run_for, run_until and the confirming helpers return at once (a
  // SIGINT or SIGTERM handler sets it): nothing the station waits for outlasts a stop request.
  void set_interrupt(const std::atomic<bool>* flag) { interrupt_ = flag; }
  bool interrupted() const { return interrupt_ && interrupt_->load(); }
  Transport& transport() { return t_; }
  const Transport& transport() const { return t_; }
  // Events since the last call (each also in the log): "link up", "link lost", "link back",
  // "vehicle: <STATUSTEXT>", "turbidity sensor at a rail" / "below its zero" / "back".
  std::vector<std::string> take_events();
  // Extra sink for every frame the vehicle sends, e.g. the UDP relay.
  void set_forward(std::function<void(const std::uint8_t*, std::size_t)> f) { forward_ = std::move(f); }
  // Bytes to the vehicle as they are (a test's noise); the log keeps the whole frames among them.
  void send_raw(const std::uint8_t* data, std::size_t n);
  // Bytes from another MAVLink tool (the UDP relay's return path): only the whole frames in them
  // go on, to the vehicle and the log, as they came; the rest is dropped and counted here.
  void relay_to_vehicle(const std::uint8_t* data, std::size_t n);
  const link::DecoderStats& relay_stats() const { return relay_frames_.stats(); }
  // Called at the end of every step (the relay's return path, the dashboard's queue). It may
  // send (command, setpoint, param_set, relay_to_vehicle) but not wait: no run_*, no confirming helper.
  void set_on_step(std::function<void()> f) { on_step_ = std::move(f); }

 private:
  template <typename Msg>
  void send(const Msg& m);
  void on_frame(const link::Frame& f);
  void on_position();  // turbidity status and dead reckoning at each LOCAL_POSITION_NED
  void event(const std::string& what);  // for take_events() and the log
  void log_event(const std::string& what);  // the log's sidecar, bounded
  void pace();
  void note_request(const std::string& key);
  void note_reply(const std::string& key);

  Transport& t_;
  StationOptions opt_;
  link::Sender sender_;
  link::Decoder decoder_;
  link::Decoder raw_frames_, relay_frames_;  // the frames among send_raw's and the relay's bytes
  link::LinkStats<4> stats_;
  VehicleState v_;
  TelemetryLog* log_ = nullptr;
  std::function<void(const std::uint8_t*, std::size_t)> forward_;
  std::function<void()> on_step_;
  std::deque<std::string> events_;
  StationDrops drops_;
  std::size_t logged_events_ = 0;
  const std::atomic<bool>* interrupt_ = nullptr;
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
