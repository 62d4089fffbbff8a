#include "microrov/station/mission.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "microrov/station/command_limits.hpp"
#include "microrov/io/read_file.hpp"
#include "microrov/station/gains_file.hpp"

namespace microrov::station {

namespace {

struct Where {
  std::string path;
  int line;
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}:{}: {}", path, line, what));
  }
};

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::optional<double> number(const toml::table& t, const char* key, const Where& w) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  const std::optional<double> v = n->value<double>();
  if (!v || !std::isfinite(*v)) Where{w.path, line_of(*n)}.fail(fmt::format("'{}' must be a finite number", key));
  return v;
}

// The longest span of time a mission may give (a step's start, a wait, a timeout): a day, more
// than the vehicle's battery lasts. Beyond it is a slip of the keyboard, and the station would
// run on for it.
constexpr double max_span_s = 86400.0;

// A span of time in seconds: a finite number and at most max_span_s (the caller checks its
// lower bound, which differs by key).
std::optional<double> seconds(const toml::table& t, const char* key, const Where& w) {
  const std::optional<double> v = number(t, key, w);
  if (v && *v > max_span_s)
    Where{w.path, line_of(*t.get(key))}.fail(fmt::format("'{}' = {:g} s is longer than a mission allows ({:g} s, a day)", key, *v, max_span_s));
  return v;
}

// One of command_limits' verdicts on a key's value: refused at the key's line, naming it.
void limit(const toml::table& t, const char* key, const Where& w, const std::string& why) {
  if (why.empty()) return;
  const toml::node* n = t.get(key);
  Where{w.path, n ? line_of(*n) : w.line}.fail(fmt::format("'{}': {}", key, why));
}

// A heading in degrees (leg, profile): one turn either way, as a yaw setpoint in radians.
void heading_limit(const toml::table& t, const char* key, const Where& w, const std::optional<double>& deg) {
  if (deg && std::abs(*deg) > 360.0) limit(t, key, w, fmt::format("{:g} deg is outside -360 .. 360 deg", *deg));
}

std::string text(const toml::table& t, const char* key, const Where& w, bool required) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) w.fail(fmt::format("'{}' is required", key));
    return {};
  }
  const std::optional<std::string> v = n->value<std::string>();
  if (!v) Where{w.path, line_of(*n)}.fail(fmt::format("'{}' must be a string", key));
  return *v;
}

std::string resolve(const std::string& file, const std::string& mission_path) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return file;
  return (std::filesystem::path(mission_path).parent_path() / p).string();
}

// [kp, ki] inline or the file name of a tune or design result.
std::pair<double, double> gains(const toml::table& t, const char* key, const Where& w, const std::string& mission_path,
                                std::vector<std::string>& warnings) {
  const toml::node& n = *t.get(key);
  const Where at{w.path, line_of(n)};
  if (const toml::array* a = n.as_array()) {
    if (a->size() != 2) at.fail(fmt::format("'{}' must be [kp, ki]", key));
    const std::optional<double> kp = (*a)[0].value<double>(), ki = (*a)[1].value<double>();
    if (!kp || !ki || !std::isfinite(*kp) || !std::isfinite(*ki)) at.fail(fmt::format("'{}' must be two numbers [kp, ki]", key));
    const std::string p = std::string(key) == "heave" ? "HV_" : "YAW_";
    for (const std::string& why : {param_error(p + "KP", *kp), param_error(p + "KI", *ki)})
      if (!why.empty()) at.fail(fmt::format("'{}': {}", key, why));
    return {*kp, *ki};
  }
  if (const std::optional<std::string> f = n.value<std::string>()) {
    GainsFile g;
    try {
      g = load_gains_file(resolve(*f, mission_path));
    } catch (const std::runtime_error& e) {
      at.fail(fmt::format("'{}': {}", key, e.what()));
    }
    if (g.axis != key) at.fail(fmt::format("'{}': {} holds gains for the {} loop", key, *f, g.axis));
    for (const std::string& why : g.warnings) warnings.push_back(fmt::format("{}:{}: {}", at.path, at.line, why));
    return {g.kp, g.ki};
  }
  at.fail(fmt::format("'{}' must be [kp, ki] or a `microrov tune --json` or `microrov design --json` file", key));
}

const std::map<std::string, std::set<std::string>>& allowed_keys() {
  static const std::map<std::string, std::set<std::string>> k = {
      {"arm", {}},
      {"disarm", {}},
      {"mode", {"mode"}},
      {"setpoint", {"depth", "yaw"}},
      {"wait", {"duration_s"}},
      {"wait_until", {"depth", "yaw", "tolerance", "timeout_s"}},
      {"param", {"name", "value"}},
      {"gains", {"heave", "yaw", "ff"}},
      {"experiment", {"profile", "axis", "amplitude", "step_s", "duration_s", "seed"}},
      {"save_params", {"file"}},
      {"surge", {"surge"}},
      {"leg", {"heading_deg", "duration_s", "surge", "depth", "turn_tolerance_deg", "turn_timeout_s", "settle_s"}},
      {"profile", {"from", "to", "step", "dwell_s", "tolerance", "timeout_s", "heading_deg"}},
  };
  return k;
}

// Keys renamed to the convention (a span of time in seconds ends in _s): the old name still
// reads, with a warning; giving both is an error.
struct Renamed {
  const char* action;
  const char* old_name;
  const char* name;
};
constexpr Renamed renamed_keys[] = {
    {"wait", "seconds", "duration_s"},
    {"wait_until", "timeout", "timeout_s"},
    {"leg", "turn_timeout", "turn_timeout_s"},
    {"profile", "timeout", "timeout_s"},
};

MissionStep parse_step(const toml::table& t, const Where& w, const std::string& mission_path, std::vector<std::string>& warnings) {
  MissionStep s;
  s.line = w.line;
  s.action = text(t, "action", w, true);
  const auto kinds = allowed_keys();
  const auto it = kinds.find(s.action);
  if (it == kinds.end()) {
    std::string names;
    for (const auto& [k, v] : kinds) names += (names.empty() ? "" : ", ") + k;
    w.fail(fmt::format("unknown action '{}' (one of: {})", s.action, names));
  }
  // The name a key has in this step's file: its deprecated one when the file uses that.
  std::map<std::string, const char*> spelled;
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (k == "action" || k == "at" || it->second.count(k)) continue;
    const Renamed* r = nullptr;
    for (const Renamed& x : renamed_keys)
      if (s.action == x.action && k == x.old_name) r = &x;
    const Where at{w.path, line_of(node)};
    if (!r) at.fail(fmt::format("'{}' is not a key of action '{}'", k, s.action));
    if (t.get(r->name)) at.fail(fmt::format("'{}' and '{}' are one key (the old and the new name): give only '{}'", k, r->name, r->name));
    spelled[r->name] = r->old_name;
    warnings.push_back(fmt::format("{}:{}: '{}' is deprecated in action '{}': use '{}'", at.path, at.line, k, s.action, r->name));
  }
  auto key = [&](const char* name) {
    const auto sp = spelled.find(name);
    return sp == spelled.end() ? name : sp->second;
  };
  s.at = seconds(t, "at", w);
  if (s.at && *s.at < 0.0) w.fail("'at' must be >= 0 s");
  const std::string& a = s.action;
  if (a == "mode") {
    static const std::map<std::string, link::Mode> modes = {{"manual", link::Mode::manual},
                                                            {"depth_hold", link::Mode::depth_hold},
                                                            {"heading_hold", link::Mode::heading_hold},
                                                            {"depth_heading_hold", link::Mode::depth_heading_hold}};
    const std::string m = text(t, "mode", w, true);
    const auto mi = modes.find(m);
    if (mi == modes.end()) w.fail(fmt::format("mode '{}' is not one of manual, depth_hold, heading_hold, depth_heading_hold", m));
    s.mode = mi->second;
  } else if (a == "setpoint" || a == "wait_until") {
    s.depth = number(t, "depth", w);
    s.yaw = number(t, "yaw", w);
    if (!s.depth && !s.yaw) w.fail(fmt::format("'{}' needs depth or yaw", a));
    if (a == "wait_until" && s.depth && s.yaw) w.fail("'wait_until' takes depth or yaw, not both");
    if (s.depth) limit(t, "depth", w, depth_setpoint_error(*s.depth));
    if (s.yaw) limit(t, "yaw", w, yaw_setpoint_error(*s.yaw));
    if (a == "wait_until") {
      s.tolerance = number(t, "tolerance", w).value_or(0.05);
      s.timeout_s = seconds(t, key("timeout_s"), w).value_or(30.0);
      if (!(s.tolerance > 0.0) || !(s.timeout_s > 0.0)) w.fail("tolerance and timeout_s must be > 0");
    }
  } else if (a == "wait") {
    const std::optional<double> sec = seconds(t, key("duration_s"), w);
    if (!sec || *sec < 0.0) w.fail("'wait' needs duration_s >= 0");
    s.duration_s = *sec;
  } else if (a == "param") {
    s.name = text(t, "name", w, true);
    if (s.name.empty() || s.name.size() > 16) w.fail("'name' must be 1 to 16 characters");
    const std::optional<double> v = number(t, "value", w);
    if (!v) w.fail("'param' needs a value");
    s.value = *v;
    const std::vector<std::string> known = param_names();
    const bool is_known = std::find(known.begin(), known.end(), s.name) != known.end();
    limit(t, is_known ? "value" : "name", w, param_error(s.name, s.value));
  } else if (a == "gains") {
    if (t.get("heave")) s.heave_gains = gains(t, "heave", w, mission_path, warnings);
    if (t.get("yaw")) s.yaw_gains = gains(t, "yaw", w, mission_path, warnings);
    s.ff = number(t, "ff", w);
    if (s.ff) limit(t, "ff", w, param_error("HV_FF", *s.ff));
    if (!s.heave_gains && !s.yaw_gains && !s.ff) w.fail("'gains' needs heave, yaw or ff");
  } else if (a == "experiment") {
    const std::string profile = text(t, "profile", w, false), axis = text(t, "axis", w, false);
    if (!profile.empty() && profile != "multistep" && profile != "prbs") w.fail("profile must be multistep or prbs");
    if (!axis.empty() && axis != "heave" && axis != "yaw") w.fail("axis must be heave or yaw");
    s.profile = profile == "prbs" ? 1 : 0;
    s.axis = axis == "yaw" ? 1 : 0;
    s.amplitude = number(t, "amplitude", w).value_or(s.amplitude);
    s.step_s = number(t, "step_s", w).value_or(s.step_s);
    s.duration_s = number(t, "duration_s", w).value_or(s.duration_s);
    s.seed = number(t, "seed", w).value_or(s.seed);
    if (!(s.duration_s > 0.0)) w.fail("duration_s must be > 0");
    // The vehicle's EXP_* parameters carry them.
    limit(t, "amplitude", w, param_error("EXP_AMP", s.amplitude));
    limit(t, "step_s", w, param_error("EXP_STEP_S", s.step_s));
    limit(t, "duration_s", w, param_error("EXP_DUR_S", s.duration_s));
    limit(t, "seed", w, param_error("EXP_SEED", s.seed));
  } else if (a == "save_params") {
    s.file = resolve(text(t, "file", w, true), mission_path);
  } else if (a == "surge") {
    const std::optional<double> v = number(t, "surge", w);
    if (!v || *v < -1.0 || *v > 1.0) w.fail("'surge' needs surge within -1 .. 1");
    s.surge = *v;
  } else if (a == "leg") {
    s.heading_deg = number(t, "heading_deg", w);
    if (!s.heading_deg) w.fail("'leg' needs heading_deg");
    heading_limit(t, "heading_deg", w, s.heading_deg);
    const std::optional<double> d = seconds(t, "duration_s", w);
    if (!d || !(*d > 0.0)) w.fail("'leg' needs duration_s > 0");
    s.duration_s = *d;
    s.surge = number(t, "surge", w).value_or(0.5);
    if (s.surge < -1.0 || s.surge > 1.0) w.fail("surge must be within -1 .. 1");
    s.depth = number(t, "depth", w);
    if (s.depth) limit(t, "depth", w, depth_setpoint_error(*s.depth));
    s.turn_tolerance_deg = number(t, "turn_tolerance_deg", w).value_or(5.0);
    s.turn_timeout_s = seconds(t, key("turn_timeout_s"), w).value_or(30.0);
    s.settle_s = seconds(t, "settle_s", w).value_or(3.0);
    if (!(s.turn_tolerance_deg > 0.0) || !(s.turn_timeout_s > 0.0) || s.settle_s < 0.0)
      w.fail("turn_tolerance_deg and turn_timeout_s must be > 0, settle_s >= 0");
  } else if (a == "profile") {
    const std::optional<double> from = number(t, "from", w), to = number(t, "to", w);
    if (!from || !to) w.fail("'profile' needs from and to (m)");
    s.from = *from;
    s.to = *to;
    if (s.from < 0.0 || s.from > 30.0 || s.to < 0.0 || s.to > 30.0) w.fail("from and to must be within 0 .. 30 m");
    s.step = number(t, "step", w).value_or(0.2);
    s.dwell_s = seconds(t, "dwell_s", w).value_or(10.0);
    s.tolerance = number(t, "tolerance", w).value_or(0.05);
    s.timeout_s = seconds(t, key("timeout_s"), w).value_or(30.0);
    if (!(s.step > 0.0) || s.dwell_s < 0.0 || !(s.tolerance > 0.0) || !(s.timeout_s > 0.0))
      w.fail("step, tolerance and timeout_s must be > 0 and dwell_s >= 0");
    if (std::abs(s.to - s.from) / s.step > 1000.0) w.fail("more than 1000 levels: make step larger");
    s.heading_deg = number(t, "heading_deg", w);
    heading_limit(t, "heading_deg", w, s.heading_deg);
  }
  return s;
}

}  // namespace

Mission load_mission(const std::string& path) {
  return parse_mission(io::read_file(path), path);
}

Mission parse_mission(const std::string& text, const std::string& path) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto line = e.source().begin.line;  // 0 when the error has no place in the file
    throw std::runtime_error(line > 0 ? fmt::format("{}:{}: {}", path, line, e.description()) : fmt::format("{}: {}", path, e.description()));
  }
  Mission m;
  m.path = path;
  m.name = root["name"].value_or(std::filesystem::path(path).stem().string());
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "name" && k != "step") Where{path, line_of(node)}.fail(fmt::format("unknown key '{}' (a mission has name and [[step]])", k));
  }
  const toml::array* steps = root["step"].as_array();
  if (!steps || steps->empty()) throw std::runtime_error(path + ": no [[step]] in the mission");
  double last_at = 0.0;
  for (const toml::node& n : *steps) {
    const toml::table* t = n.as_table();
    const Where w{path, line_of(n)};
    if (!t) w.fail("a step must be a table ([[step]])");
    MissionStep s = parse_step(*t, w, path, m.warnings);
    if (s.at) {
      if (*s.at < last_at) w.fail(fmt::format("'at' = {} s comes before an earlier step's {} s", *s.at, last_at));
      last_at = *s.at;
    }
    m.steps.push_back(std::move(s));
  }
  return m;
}

}  // namespace microrov::station
