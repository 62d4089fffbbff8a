#include "microrov/station/live_state.hpp"

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "finite_or_null.hpp"
#include "microrov/link/vehicle_flags.hpp"
#include "microrov/station/command_limits.hpp"
#include "microrov/station/station.hpp"

namespace microrov::station {

namespace {
const std::map<std::string, link::Mode>& modes() {
  static const std::map<std::string, link::Mode> m = {{"disarmed", link::Mode::disarmed},
                                                      {"manual", link::Mode::manual},
                                                      {"depth_hold", link::Mode::depth_hold},
                                                      {"heading_hold", link::Mode::heading_hold},
                                                      {"depth_heading_hold", link::Mode::depth_heading_hold},
                                                      {"experiment", link::Mode::experiment}};
  return m;
}

std::string mode_name(link::Mode m) {
  for (const auto& [name, mode] : modes())
    if (mode == m) return name;
  return "unknown";
}

bool is_number(const nlohmann::json& j, const char* k) { return j.contains(k) && j[k].is_number() && std::isfinite(j[k].get<double>()); }
}  // namespace

void LiveState::update(const Station& st, const MissionStatus& mission, const std::vector<std::string>& new_events) {
  const VehicleState& v = st.vehicle();
  auto named = [&](const char* n) { return v.named.count(n) ? static_cast<double>(v.named.at(n)) : std::nan(""); };
  if (v.position && v.attitude) {
    const double t = v.position->time_boot_ms * 1e-3;
    if (t < last_t_) series_.clear();  // the vehicle restarted
    if (t != last_t_) {
      series_.push_back({t, v.position->z, named("depth_sp"), v.attitude->yaw, named("yaw_sp"), named("u_heave"), named("u_yaw"),
                         v.turbidity_ntu ? static_cast<double>(*v.turbidity_ntu) : std::nan(""),
                         v.track ? v.track->north_m : std::nan(""), v.track ? v.track->east_m : std::nan("")});
      while (!series_.empty() && (series_.front()[0] < t - window_s_ || series_.size() > max_series_rows)) series_.pop_front();
      last_t_ = t;
    }
  }
  for (const std::string& e : new_events) {
    events_.push_back(e);
    if (events_.size() > 20) events_.pop_front();
  }
  if (last_build_ >= 0.0 && st.now() - last_build_ < 0.1 && st.now() >= last_build_) return;
  last_build_ = st.now();
  nlohmann::json j = build(st, mission);
  const std::lock_guard<std::mutex> lock(m_);
  snapshot_ = std::move(j);
}

nlohmann::json LiveState::build(const Station& st, const MissionStatus& mission) const {
  const VehicleState& v = st.vehicle();
  const LinkReport l = st.link();
  nlohmann::json j;
  j["t"] = st.now();
  j["transport"] = st.transport().describe();
  j["connected"] = l.connected;
  j["armed"] = v.armed();
  j["mode"] = v.mode() ? nlohmann::json(mode_name(*v.mode())) : nlohmann::json(nullptr);
  const unsigned flags = v.flags();
  j["flags"] = {{"params_defaulted", (flags & link::flag_params_defaulted) != 0},
                {"link_lost", (flags & link::flag_link_lost) != 0},
                {"depth_fault", (flags & link::flag_depth_fault) != 0},
                {"gyro_fault", (flags & link::flag_gyro_fault) != 0},
                {"ascending", (flags & link::flag_ascending) != 0},
                {"reset_watchdog", (flags & link::flag_reset_watchdog) != 0},
                {"turbidity_rail", (flags & link::flag_turb_rail) != 0},
                {"turbidity_below_zero", (flags & link::flag_turb_range) != 0}};
  j["link"] = {{"frames", l.frames}, {"lost", l.lost}, {"crc_errors", l.crc_errors}, {"bytes_dropped", l.bytes_dropped},
               {"sent", l.sent},     {"latency_ms", {{"mean", l.latency_mean_ms}, {"max", l.latency_max_ms}, {"samples", l.latency_samples}}},
               {"link_losses", l.link_losses}};
  auto named = [&](const char* n) { return v.named.count(n) ? finite_or_null(v.named.at(n)) : nlohmann::json(nullptr); };
  nlohmann::json veh;
  veh["depth_m"] = v.position ? finite_or_null(v.position->z) : nlohmann::json(nullptr);
  veh["yaw_rad"] = v.attitude ? finite_or_null(v.attitude->yaw) : nlohmann::json(nullptr);
  veh["yaw_rate_rad_s"] = v.attitude ? finite_or_null(v.attitude->yawspeed) : nlohmann::json(nullptr);
  veh["depth_sp_m"] = named("depth_sp");
  veh["yaw_sp_rad"] = named("yaw_sp");
  veh["u_heave"] = named("u_heave");
  veh["u_yaw"] = named("u_yaw");
  veh["servo"] = v.servo ? nlohmann::json({v.servo->servo_raw[0], v.servo->servo_raw[1], v.servo->servo_raw[2]})
                         : nlohmann::json(nullptr);
  static const char* status_names[] = {"ok", "rail", "none", "below_zero"};
  veh["turbidity_ntu"] = v.turbidity_ntu ? finite_or_null(*v.turbidity_ntu) : nlohmann::json(nullptr);
  veh["turbidity_status"] = status_names[static_cast<int>(v.turbidity_status)];
  veh["north_m"] = v.track ? finite_or_null(v.track->north_m) : nlohmann::json(nullptr);
  veh["east_m"] = v.track ? finite_or_null(v.track->east_m) : nlohmann::json(nullptr);
  veh["speed_m_s"] = v.track ? finite_or_null(v.track->speed_m_s) : nlohmann::json(nullptr);
  j["vehicle"] = veh;
  static const char* names[] = {"t", "depth_m", "depth_sp_m", "yaw_rad", "yaw_sp_rad", "u_heave", "u_yaw",
                                "turbidity_ntu", "north_m", "east_m"};
  static_assert(std::size(names) == std::tuple_size_v<Row>);
  nlohmann::json series = nlohmann::json::object();
  for (std::size_t c = 0; c < std::size(names); ++c) {
    nlohmann::json col = nlohmann::json::array();
    for (const auto& row : series_) col.push_back(finite_or_null(row[c]));
    series[names[c]] = std::move(col);
  }
  j["series"] = std::move(series);
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [id, value] : v.params) params[id] = finite_or_null(value);
  j["params"] = std::move(params);
  j["mission"] = {{"name", mission.name}, {"state", mission.state}, {"step", mission.step}, {"steps", mission.steps},
                  {"message", mission.message}};
  j["events"] = nlohmann::json(std::vector<std::string>(events_.begin(), events_.end()));
  return j;
}

std::vector<nlohmann::json> LiveState::take_commands() {
  const std::lock_guard<std::mutex> lock(m_);
  std::vector<nlohmann::json> out(commands_.begin(), commands_.end());
  commands_.clear();
  return out;
}

nlohmann::json LiveState::snapshot() const {
  const std::lock_guard<std::mutex> lock(m_);
  return snapshot_;
}

nlohmann::json LiveState::queue_command(const nlohmann::json& c) {
  auto no = [](const std::string& why) { return nlohmann::json{{"ok", false}, {"message", why}}; };
  if (!c.is_object() || !c.contains("action") || !c["action"].is_string()) return no("a command is {\"action\": ...}");
  const std::string a = c["action"];
  if (a == "mode") {
    if (!c.contains("mode") || !c["mode"].is_string() || !modes().count(c["mode"].get<std::string>()) || c["mode"] == "experiment")
      return no("mode must be one of disarmed, manual, depth_hold, heading_hold, depth_heading_hold");
  } else if (a == "setpoint") {
    if (!c.contains("depth") && !c.contains("yaw")) return no("setpoint needs a finite depth or yaw");
    for (const char* k : {"depth", "yaw"}) {
      if (!c.contains(k)) continue;
      const double v = is_number(c, k) ? c[k].get<double>() : std::nan("");
      if (const std::string why = k[0] == 'd' ? depth_setpoint_error(v) : yaw_setpoint_error(v); !why.empty()) return no(why);
    }
  } else if (a == "param") {
    if (!c.contains("name") || !c["name"].is_string() || c["name"].get<std::string>().empty() || c["name"].get<std::string>().size() > 16)
      return no("param needs a name of 1 to 16 characters");
    if (!is_number(c, "value")) return no("param needs a finite value");
    if (const std::string why = param_error(c["name"], c["value"].get<double>()); !why.empty()) return no(why);
  } else if (a == "mission") {
    if (!c.contains("run") || !c["run"].is_boolean()) return no("mission needs run: true or false");
  } else if (a != "arm" && a != "disarm") {
    return no("unknown action '" + a + "'");
  }
  // Only the keys the action has go on: whatever else a request carries is neither kept nor logged.
  const std::map<std::string, std::vector<const char*>> keys = {
      {"mode", {"mode"}}, {"setpoint", {"depth", "yaw"}}, {"param", {"name", "value"}}, {"mission", {"run"}}};
  nlohmann::json q = {{"action", a}};
  if (keys.count(a))
    for (const char* k : keys.at(a))
      if (c.contains(k) && (a != "setpoint" || is_number(c, k))) q[k] = c[k];
  const std::lock_guard<std::mutex> lock(m_);
  if (commands_.size() > 100) return no("too many commands queued");
  commands_.push_back(std::move(q));
  return {{"ok", true}, {"message", a + " sent"}};
}

std::string apply_command(Station& st, const nlohmann::json& c) {
  const std::string a = c.at("action");
  if (a == "arm" || a == "disarm") {
    st.request_arm(a == "arm");
  } else if (a == "mode") {
    const link::Mode m = modes().at(c.at("mode").get<std::string>());
    if (m == link::Mode::disarmed) st.request_arm(false);
    else st.request_mode(m);
  } else if (a == "setpoint") {
    const float d = is_number(c, "depth") ? c["depth"].get<float>() : std::nanf("");
    const float y = is_number(c, "yaw") ? c["yaw"].get<float>() : std::nanf("");
    st.setpoint(d, y);
  } else if (a == "param") {
    st.param_set(c.at("name").get<std::string>(), c.at("value").get<float>());
  }
  return "dashboard: " + c.dump();
}

}  // namespace microrov::station
