#include "microrov/io/json_text.hpp"
#include "microrov/station/station.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>

#include "microrov/io/atomic_file.hpp"
#include "microrov/link/vehicle_flags.hpp"
#include "microrov/station/telemetry_log.hpp"
#include "microrov/station/vehicle_text.hpp"
#include "microrov/vehicle/record.hpp"

namespace microrov::station {

namespace {
constexpr std::uint8_t vehicle_sysid = 1, vehicle_compid = 1;
constexpr std::uint8_t mav_type_gcs = 6, mav_autopilot_invalid = 8;

// A text field of a vehicle's message, made printable.
template <std::size_t N>
std::string text_of(const char (&s)[N]) {
  char buf[N + 1];
  const std::size_t n = link::copy_text(buf, sizeof buf, s);
  return printable_text(std::string_view(buf, n));
}

// Cut at max_event_chars (never inside a UTF-8 sequence), saying how much was cut.
std::string bounded_text(const std::string& s, std::uint64_t& cut) {
  if (s.size() <= max_event_chars) return s;
  std::size_t n = max_event_chars;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  ++cut;
  return s.substr(0, n) + " [" + std::to_string(s.size() - n) + " bytes cut]";
}

}  // namespace

unsigned VehicleState::flags() const {
  const auto f = named.find("flags");
  if (f == named.end() || !(f->second >= 0.0f && f->second <= 16777216.0f) || f->second != std::floor(f->second)) return 0u;
  return static_cast<unsigned>(f->second);
}

std::optional<link::Mode> VehicleState::mode() const {
  link::Mode m;
  if (heartbeat && heartbeat->mode(m)) return m;
  return std::nullopt;
}

Station::Station(Transport& t, StationOptions opt) : t_(t), opt_(opt), sender_(opt.sysid, opt.compid), dr_(opt_.model) {}

Station::~Station() = default;

template <typename Msg>
void Station::send(const Msg& m) {
  if (now() < silent_until_) return;
  std::uint8_t buf[link::frame_capacity<Msg>()];
  const std::uint16_t n = sender_.encode(buf, m);
  t_.send(buf, n);
  ++sent_;
  if (log_) log_->raw(buf, n, now());
}

void Station::send_raw(const std::uint8_t* data, std::size_t n) {
  if (now() < silent_until_) return;
  t_.send(data, n);
  // A tlog holds MAVLink records, never a datagram's or a test's noise.
  raw_frames_.push(data, n, [&](const link::Frame& f) {
    if (log_) log_->raw(f.data, f.size, now());
  });
}

void Station::relay_to_vehicle(const std::uint8_t* data, std::size_t n) {
  if (now() < silent_until_) return;
  relay_frames_.push(data, n, [&](const link::Frame& f) {
    t_.send(f.data, f.size);
    if (log_) log_->raw(f.data, f.size, now());
  });
}

void Station::heartbeat() {
  link::Heartbeat h;
  h.type = mav_type_gcs;
  h.autopilot = mav_autopilot_invalid;
  h.system_status = link::mav_state_active;
  send(h);
  next_heartbeat_ = now() + opt_.heartbeat_period_s;
}

void Station::step() {
  if (now() >= next_heartbeat_ && now() >= silent_until_) heartbeat();
  const std::vector<std::uint8_t> bytes = t_.advance(opt_.step_s);
  if (!bytes.empty()) {
    decoder_.push(bytes.data(), bytes.size(), [this](const link::Frame& f) { on_frame(f); });
  }
  const bool up = now() - last_vehicle_heartbeat_ <= opt_.link_timeout_s;
  if (connected_ && !up) {
    ++link_losses_;
    event("link lost");
  } else if (!connected_ && up) {
    event(link_losses_ > 0 ? "link back" : "link up");
  }
  connected_ = up;
  if (on_step_) on_step_();
  pace();
}

void Station::pace() {
  if (t_.real_time() || opt_.speed <= 0.0) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (pace_wall0_ < 0.0) {
    pace_wall0_ = wall;
    pace_link0_ = now();
    return;
  }
  const double ahead = (now() - pace_link0_) / opt_.speed - (wall - pace_wall0_);
  if (ahead > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
}

void Station::on_frame(const link::Frame& f) {
  if (f.sysid() == opt_.sysid) return;  // our own frames echoed
  stats_.record(f);
  if (log_) log_->raw(f.data, f.size, now());
  if (forward_) forward_(f.data, f.size);
  if (f.sysid() != vehicle_sysid) return;
  link::Heartbeat hb;
  link::Attitude att;
  link::LocalPositionNed pos;
  link::ServoOutputRaw servo;
  link::NamedValueFloat nv;
  link::ParamValue pv;
  link::CommandAck ack;
  link::Statustext st;
  if (link::decode(f, hb)) {
    v_.heartbeat = hb;
    ++v_.heartbeats;
    last_vehicle_heartbeat_ = now();
  } else if (link::decode(f, att)) {
    v_.attitude = att;
  } else if (link::decode(f, pos)) {
    v_.position = pos;
    on_position();
    if (log_) log_->sample(v_, t_.truth(), t_.true_turbidity_ntu());
  } else if (link::decode(f, servo)) {
    v_.servo = servo;
  } else if (link::decode(f, nv)) {
    const std::string name = text_of(nv.name);
    if (v_.named.size() >= max_named_values && v_.named.count(name) == 0) {
      ++drops_.named_values;
      return;
    }
    v_.named[name] = nv.value;
    if (name == "turb") turbidity_since_position_ = true;
  } else if (link::decode(f, pv)) {
    const std::string id = text_of(pv.param_id);
    if (v_.params.size() >= max_params && v_.params.count(id) == 0) {
      ++drops_.params;
      return;
    }
    v_.params[id] = pv.param_value;
    v_.param_count = pv.param_count;
    note_reply("param " + id);
  } else if (link::decode(f, ack)) {
    note_reply("cmd " + std::to_string(ack.command));
    last_ack_[ack.command] = ack.result;
    v_.ack = ack;
  } else if (link::decode(f, st)) {
    const std::string text = text_of(st.text);
    if (v_.statustext.size() >= 2 * max_statustexts) {  // by halves: amortised O(1) per text
      const std::size_t old = v_.statustext.size() - max_statustexts + 1;
      v_.statustext.erase(v_.statustext.begin(), v_.statustext.begin() + static_cast<std::ptrdiff_t>(old));
      drops_.statustexts += old;
    }
    v_.statustext.push_back(text);
    event("vehicle: " + text);
  }
}

void Station::on_position() {
  const unsigned bits = v_.flags();
  const bool rail = (bits & link::flag_turb_rail) != 0, below_zero = (bits & link::flag_turb_range) != 0;
  const TurbidityStatus before = v_.turbidity_status;
  if (turbidity_since_position_ && !rail && !below_zero) {
    v_.turbidity_ntu = v_.named.at("turb");
    v_.turbidity_status = TurbidityStatus::ok;
  } else {
    v_.turbidity_ntu.reset();
    v_.turbidity_status = rail ? TurbidityStatus::rail : (below_zero ? TurbidityStatus::below_zero : TurbidityStatus::none);
  }
  turbidity_since_position_ = false;
  const TurbidityStatus now_is = v_.turbidity_status;
  if (now_is != before && now_is == TurbidityStatus::rail) event("turbidity sensor at a rail");
  if (now_is != before && now_is == TurbidityStatus::below_zero) event("turbidity sensor below its zero");
  if (now_is == TurbidityStatus::ok && (before == TurbidityStatus::rail || before == TurbidityStatus::below_zero))
    event("turbidity sensor back");
  if (v_.servo && v_.attitude) {
    // SERVO_OUTPUT_RAW: servo2 left, servo3 right, 1500 + the command in units.
    dr_.update(v_.position->time_boot_ms * 1e-3, v_.servo->servo_raw[1] - 1500.0, v_.servo->servo_raw[2] - 1500.0,
               v_.attitude->yaw, v_.position->z);
    v_.track = PlanarTrack{dr_.north_m(), dr_.east_m(), dr_.speed_m_s()};
  }
}

void Station::event(const std::string& what) {
  const std::string text = bounded_text(what, drops_.events_cut);
  if (events_.size() >= max_pending_events) {
    events_.pop_front();
    ++drops_.events_untaken;
  }
  events_.push_back(text);
  log_event(text);
}

void Station::annotate(const std::string& what) { log_event(bounded_text(what, drops_.events_cut)); }

void Station::log_event(const std::string& what) {
  if (!log_) return;
  if (logged_events_ >= max_logged_events) {
    ++drops_.events_unlogged;
    return;
  }
  ++logged_events_;
  log_->event(now(), what);
}

void Station::note_request(const std::string& key) { pending_[key] = now(); }

void Station::note_reply(const std::string& key) {
  const auto it = pending_.find(key);
  if (it == pending_.end()) return;
  const double ms = (now() - it->second) * 1000.0;
  latency_sum_ms_ += ms;
  latency_max_ms_ = std::max(latency_max_ms_, ms);
  ++latency_n_;
  pending_.erase(it);
}

void Station::run_for(double seconds) {
  const double end = now() + seconds;
  while (now() < end && !interrupted()) step();
}

bool Station::run_until(const std::function<bool()>& done, double timeout_s) {
  const double end = now() + timeout_s;
  while (!done()) {
    if (now() >= end || interrupted()) return false;
    step();
  }
  return true;
}

void Station::command(std::uint16_t cmd, float p1, float p2, float p3, float p4) {
  link::CommandLong c;
  c.command = cmd;
  c.param[0] = p1;
  c.param[1] = p2;
  c.param[2] = p3;
  c.param[3] = p4;
  c.target_system = vehicle_sysid;
  c.target_component = vehicle_compid;
  note_request("cmd " + std::to_string(cmd));
  send(c);
}

void Station::setpoint(float depth_m, float yaw_rad) {
  send(link::depth_yaw_target(depth_m, yaw_rad, vehicle_sysid, vehicle_compid,
                              static_cast<std::uint32_t>(std::llround(now() * 1000.0))));
}

void Station::manual_control(std::int16_t x, std::int16_t z, std::int16_t r) {
  link::ManualControl m;
  m.x = x;
  m.z = z;
  m.r = r;
  m.target = vehicle_sysid;
  send(m);
}

void Station::param_set(const std::string& id, float value) {
  link::ParamSet p;
  p.param_value = value;
  p.target_system = vehicle_sysid;
  p.target_component = vehicle_compid;
  p.param_type = link::mav_param_type_real32;
  link::set_text(p.param_id, id.c_str());
  note_request("param " + id);
  send(p);
}

void Station::param_request(const std::string& id) {
  link::ParamRequestRead r;
  r.target_system = vehicle_sysid;
  r.target_component = vehicle_compid;
  link::set_text(r.param_id, id.c_str());
  note_request("param " + id);
  send(r);
}

void Station::param_request_list() {
  link::ParamRequestList r;
  r.target_system = vehicle_sysid;
  r.target_component = vehicle_compid;
  send(r);
}

std::optional<std::uint8_t> Station::command_ack(std::uint16_t cmd, float p1, float p2, float p3, float p4) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    last_ack_.erase(cmd);
    command(cmd, p1, p2, p3, p4);
    if (run_until([&] { return last_ack_.count(cmd) != 0; }, 1.0)) return last_ack_.at(cmd);
  }
  return std::nullopt;
}

bool Station::set_mode(link::Mode m) {
  if (command_ack(link::mav_cmd_do_set_mode, 1.0f, static_cast<float>(m)) != link::mav_result_accepted) return false;
  // The mode shows in the vehicle's next HEARTBEAT (1 Hz).
  return run_until([&] { return v_.mode() == m; }, 2.5);
}

bool Station::apply_param(const std::string& id, double value) {
  // Parameters travel as float32 both ways: the echo must be exactly the float32 sent.
  if (!(std::abs(value) <= static_cast<double>(std::numeric_limits<float>::max())))
    throw std::invalid_argument(fmt::format("{} = {:g}: not a number a float32 parameter can hold", id, value));
  const auto asked = static_cast<float>(value);
  for (int attempt = 0; attempt < 3; ++attempt) {
    v_.params.erase(id);
    param_set(id, asked);
    if (run_until([&] { return v_.params.count(id) != 0; }, 1.0)) return v_.params.at(id) == asked;
  }
  return false;
}

bool Station::read_all_params(double timeout_s) {
  const double end = now() + timeout_s;
  v_.params.clear();
  v_.param_count = 0;
  param_request_list();
  auto all = [&] { return v_.param_count > 0 && v_.params.size() >= v_.param_count; };
  // The vehicle sends one per control tick; wait while they keep coming.
  std::size_t had = 0;
  double last_progress = now();
  run_until([&] {
    if (v_.params.size() != had) {
      had = v_.params.size();
      last_progress = now();
    }
    return all() || now() - last_progress > 1.0;
  }, timeout_s);
  while (!all() && now() < end && v_.param_count > 0) {
    // Ask by index for what is missing (PARAM_REQUEST_READ with the index, id empty).
    link::ParamRequestRead r;
    r.target_system = vehicle_sysid;
    r.target_component = vehicle_compid;
    for (std::uint16_t i = 0; i < v_.param_count && v_.params.size() < v_.param_count; ++i) {
      r.param_index = static_cast<std::int16_t>(i);
      send(r);
    }
    run_for(0.5);
  }
  return all();
}

std::optional<std::size_t> Station::save_params(const std::string& path) {
  if (!read_all_params()) return std::nullopt;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [id, v] : v_.params) j[id] = v;
  io::write_file_atomically(path, io::json_text(j) + "\n");
  return j.size();
}

LinkReport Station::link() const {
  LinkReport r;
  r.frames = stats_.received();
  r.lost = stats_.lost();
  r.crc_errors = decoder_.stats().crc_errors;
  r.bytes_dropped = decoder_.stats().bytes_dropped;
  r.sent = sent_;
  r.bytes_unsent = t_.bytes_unsent();
  r.latency_samples = latency_n_;
  r.latency_mean_ms = latency_n_ ? latency_sum_ms_ / static_cast<double>(latency_n_) : 0.0;
  r.latency_max_ms = latency_max_ms_;
  r.link_losses = link_losses_;
  r.connected = connected_;
  return r;
}

std::vector<std::string> Station::take_events() {
  std::vector<std::string> e(std::make_move_iterator(events_.begin()), std::make_move_iterator(events_.end()));
  events_.clear();
  return e;
}

}  // namespace microrov::station
