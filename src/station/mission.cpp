#include "microrov/station/mission.hpp"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <toml++/toml.h>

#include "microrov/io/read_file.hpp"
#include "microrov/station/gains_file.hpp"
#include "microrov/station/station.hpp"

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
  s.at = number(t, "at", w);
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
    if (s.depth && (*s.depth < 0.0 || *s.depth > 30.0)) w.fail("depth must be within 0 .. 30 m");
    if (a == "wait_until") {
      s.tolerance = number(t, "tolerance", w).value_or(0.05);
      s.timeout_s = number(t, key("timeout_s"), w).value_or(30.0);
      if (!(s.tolerance > 0.0) || !(s.timeout_s > 0.0)) w.fail("tolerance and timeout_s must be > 0");
    }
  } else if (a == "wait") {
    const std::optional<double> sec = number(t, key("duration_s"), w);
    if (!sec || *sec < 0.0) w.fail("'wait' needs duration_s >= 0");
    s.duration_s = *sec;
  } else if (a == "param") {
    s.name = text(t, "name", w, true);
    if (s.name.empty() || s.name.size() > 16) w.fail("'name' must be 1 to 16 characters");
    const std::optional<double> v = number(t, "value", w);
    if (!v) w.fail("'param' needs a value");
    s.value = *v;
  } else if (a == "gains") {
    if (t.get("heave")) s.heave_gains = gains(t, "heave", w, mission_path, warnings);
    if (t.get("yaw")) s.yaw_gains = gains(t, "yaw", w, mission_path, warnings);
    s.ff = number(t, "ff", w);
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
  } else if (a == "save_params") {
    s.file = resolve(text(t, "file", w, true), mission_path);
  } else if (a == "surge") {
    const std::optional<double> v = number(t, "surge", w);
    if (!v || *v < -1.0 || *v > 1.0) w.fail("'surge' needs surge within -1 .. 1");
    s.surge = *v;
  } else if (a == "leg") {
    s.heading_deg = number(t, "heading_deg", w);
    if (!s.heading_deg) w.fail("'leg' needs heading_deg");
    const std::optional<double> d = number(t, "duration_s", w);
    if (!d || !(*d > 0.0)) w.fail("'leg' needs duration_s > 0");
    s.duration_s = *d;
    s.surge = number(t, "surge", w).value_or(0.5);
    if (s.surge < -1.0 || s.surge > 1.0) w.fail("surge must be within -1 .. 1");
    s.depth = number(t, "depth", w);
    if (s.depth && (*s.depth < 0.0 || *s.depth > 30.0)) w.fail("depth must be within 0 .. 30 m");
    s.turn_tolerance_deg = number(t, "turn_tolerance_deg", w).value_or(5.0);
    s.turn_timeout_s = number(t, key("turn_timeout_s"), w).value_or(30.0);
    s.settle_s = number(t, "settle_s", w).value_or(3.0);
    if (!(s.turn_tolerance_deg > 0.0) || !(s.turn_timeout_s > 0.0) || s.settle_s < 0.0)
      w.fail("turn_tolerance_deg and turn_timeout_s must be > 0, settle_s >= 0");
  } else if (a == "profile") {
    const std::optional<double> from = number(t, "from", w), to = number(t, "to", w);
    if (!from || !to) w.fail("'profile' needs from and to (m)");
    s.from = *from;
    s.to = *to;
    if (s.from < 0.0 || s.from > 30.0 || s.to < 0.0 || s.to > 30.0) w.fail("from and to must be within 0 .. 30 m");
    s.step = number(t, "step", w).value_or(0.2);
    s.dwell_s = number(t, "dwell_s", w).value_or(10.0);
    s.tolerance = number(t, "tolerance", w).value_or(0.05);
    s.timeout_s = number(t, key("timeout_s"), w).value_or(30.0);
    if (!(s.step > 0.0) || s.dwell_s < 0.0 || !(s.tolerance > 0.0) || !(s.timeout_s > 0.0))
      w.fail("step, tolerance and timeout_s must be > 0 and dwell_s >= 0");
    if (std::abs(s.to - s.from) / s.step > 1000.0) w.fail("more than 1000 levels: make step larger");
    s.heading_deg = number(t, "heading_deg", w);
  }
  return s;
}

}  // namespace

Mission load_mission(const std::string& path) {
  const std::string text = io::read_file(path);  // a directory is named, not read as no steps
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

MissionResult run_mission(Station& st, const Mission& m, const std::function<bool()>& stop,
                          const std::function<void(std::size_t)>& progress) {
  MissionResult r;
  bool stopped = false;
  const double t0 = st.now();
  std::optional<float> depth_sp, yaw_sp;
  std::optional<std::int16_t> surge;  // MANUAL_CONTROL x
  double next_resend = 0.0;
  // Steps the station, re-sending the setpoint and the surge every second.
  auto run_until = [&](const std::function<bool()>& done, double timeout) {
    return st.run_until([&] {
      if (stop && stop()) stopped = true;
      if (stopped) return true;
      if ((depth_sp || yaw_sp || surge) && st.now() >= next_resend) {
        if (depth_sp || yaw_sp) st.setpoint(depth_sp.value_or(std::nanf("")), yaw_sp.value_or(std::nanf("")));
        if (surge) st.manual_control(*surge);
        next_resend = st.now() + 1.0;
      }
      return done();
    }, timeout);
  };
  auto set_surge = [&](double fraction) {
    surge = static_cast<std::int16_t>(std::lround(fraction * 1000.0));
    next_resend = st.now();
    run_until([] { return true; }, 0.0);
  };
  auto wait_for = [&](double seconds) {
    const double end = st.now() + seconds;
    run_until([&] { return st.now() >= end; }, seconds + 1.0);
  };
  // Survey steps hold depth and heading: the setpoints first (the vehicle's own, when none was
  // given), so that engaging the hold does not kick.
  auto hold = [&]() -> std::string {
    const VehicleState& v = st.vehicle();
    if (v.mode() == link::Mode::depth_heading_hold) return {};
    if (!v.armed()) return "the vehicle is not armed";
    if (!depth_sp && v.position) depth_sp = v.position->z;
    if (!yaw_sp && v.attitude) yaw_sp = v.attitude->yaw;
    next_resend = st.now();
    run_until([] { return true; }, 0.0);
    if (!st.set_mode(link::Mode::depth_heading_hold)) return "the vehicle did not enter depth+heading hold";
    return {};
  };
  auto heading_rad = [](double deg) { return std::remainder(deg * std::numbers::pi / 180.0, 2.0 * std::numbers::pi); };
  auto heading_within = [&](double tolerance_rad) {
    const VehicleState& v = st.vehicle();
    return yaw_sp && v.attitude &&
           std::abs(std::remainder(static_cast<double>(v.attitude->yaw) - static_cast<double>(*yaw_sp), 2.0 * std::numbers::pi)) <= tolerance_rad;
  };
  auto depth_within = [&](double target, double tolerance) {
    const VehicleState& v = st.vehicle();
    return v.position && std::abs(static_cast<double>(v.position->z) - target) <= tolerance;
  };
  std::size_t legs = 0, casts = 0;
  for (const MissionStep& s : m.steps) {
    const std::string where = fmt::format("{}:{}: step '{}'", m.path, s.line, s.action);
    auto fail = [&](const std::string& why) {
      if (surge && *surge != 0) st.manual_control(0);  // a failed survey leaves no thrust on
      r.failure = where + ": " + (stopped ? std::string("stopped before its end (the dashboard's Stop, or a signal)") : why);
      r.duration_s = st.now() - t0;
      return r;
    };
    if (progress) progress(r.steps_done);
    if (s.at) run_until([&] { return st.now() - t0 >= *s.at; }, *s.at + 1.0);
    if (stopped || (stop && stop())) return fail("stopped before its end (the dashboard's Stop, or a signal)");
    const std::string& a = s.action;
    if (a == "arm" || a == "disarm") {
      if (!st.arm(a == "arm")) return fail("refused or not acknowledged (is the link up?)");
      if (!run_until([&] { return st.vehicle().armed() == (a == "arm"); }, 2.5)) return fail("the heartbeat does not show it");
    } else if (a == "mode") {
      if (!st.set_mode(s.mode)) return fail("refused or not shown by the heartbeat");
    } else if (a == "setpoint") {
      if (s.depth) depth_sp = static_cast<float>(*s.depth);
      if (s.yaw) yaw_sp = static_cast<float>(*s.yaw);
      next_resend = st.now();  // now
      run_until([] { return true; }, 0.0);
    } else if (a == "wait") {
      wait_for(s.duration_s);
    } else if (a == "wait_until") {
      auto near = [&] {
        const VehicleState& v = st.vehicle();
        if (s.depth) return depth_within(*s.depth, s.tolerance);
        return v.attitude && std::abs(static_cast<double>(v.attitude->yaw) - *s.yaw) <= s.tolerance;
      };
      if (!run_until(near, s.timeout_s)) return fail(fmt::format("not within {} of the target after {} s", s.tolerance, s.timeout_s));
    } else if (a == "param") {
      if (!st.apply_param(s.name, static_cast<float>(s.value))) return fail(fmt::format("{} = {} not kept by the vehicle", s.name, s.value));
    } else if (a == "gains") {
      std::vector<std::pair<std::string, double>> set;
      if (s.heave_gains) set.insert(set.end(), {{"HV_KP", s.heave_gains->first}, {"HV_KI", s.heave_gains->second}});
      if (s.yaw_gains) set.insert(set.end(), {{"YAW_KP", s.yaw_gains->first}, {"YAW_KI", s.yaw_gains->second}});
      if (s.ff) set.emplace_back("HV_FF", *s.ff);
      for (const auto& [id, v] : set)
        if (!st.apply_param(id, static_cast<float>(v))) return fail(fmt::format("{} = {} not kept by the vehicle", id, v));
    } else if (a == "experiment") {
      const std::pair<const char*, double> set[] = {{"EXP_PROFILE", s.profile}, {"EXP_AXIS", s.axis},
                                                    {"EXP_AMP", s.amplitude},  {"EXP_STEP_S", s.step_s},
                                                    {"EXP_DUR_S", s.duration_s}, {"EXP_SEED", s.seed}};
      for (const auto& [id, v] : set)
        if (!st.apply_param(id, static_cast<float>(v))) return fail(fmt::format("{} = {} not kept by the vehicle", id, v));
      if (!st.set_mode(link::Mode::experiment)) return fail("the vehicle did not enter the experiment mode (armed?)");
      if (!run_until([&] { return st.vehicle().mode() != link::Mode::experiment; }, s.duration_s + 5.0))
        return fail("the experiment did not end in time");
      if (st.vehicle().mode() != link::Mode::manual) return fail("the experiment ended in another mode than manual");
    } else if (a == "save_params") {
      if (!st.save_params(s.file)) return fail("not every parameter came back");
    } else if (a == "surge") {
      set_surge(s.surge);
    } else if (a == "leg") {
      if (s.depth) depth_sp = static_cast<float>(*s.depth);
      yaw_sp = static_cast<float>(heading_rad(*s.heading_deg));
      set_surge(0.0);
      if (const std::string why = hold(); !why.empty()) return fail(why);
      ++legs;
      st.annotate(fmt::format("leg {}: turning to {} deg", legs, *s.heading_deg));
      // Surging starts once heading and depth have settled: a turn's overshoot or a dive's
      // coupling into yaw would otherwise be carried into the leg.
      double near_since = -1.0;
      auto settled = [&] {
        const bool near = heading_within(s.turn_tolerance_deg * std::numbers::pi / 180.0) &&
                          (!depth_sp || depth_within(static_cast<double>(*depth_sp), 0.05));
        if (!near) near_since = -1.0;
        else if (near_since < 0.0) near_since = st.now();
        return near && st.now() - near_since >= s.settle_s;
      };
      if (!run_until(settled, s.turn_timeout_s))
        return fail(fmt::format("heading and depth did not settle within {} deg of {} deg and 5 cm of {} m in {} s",
                                s.turn_tolerance_deg, *s.heading_deg, depth_sp.value_or(std::nanf("")), s.turn_timeout_s));
      st.annotate(fmt::format("leg {}: surge {} for {} s", legs, s.surge, s.duration_s));
      set_surge(s.surge);
      wait_for(s.duration_s);
      set_surge(0.0);
      st.annotate(fmt::format("leg {}: done", legs));
    } else if (a == "profile") {
      if (s.heading_deg) yaw_sp = static_cast<float>(heading_rad(*s.heading_deg));
      set_surge(0.0);
      if (const std::string why = hold(); !why.empty()) return fail(why);
      ++casts;
      const double dir = s.to >= s.from ? 1.0 : -1.0;
      const auto levels = static_cast<int>(std::floor(std::abs(s.to - s.from) / s.step + 1e-9)) + 1;
      for (int k = 0; k < levels; ++k) {
        const double level = s.from + dir * k * s.step;
        depth_sp = static_cast<float>(level);
        next_resend = st.now();
        st.annotate(fmt::format("profile {}: level {:.3f} m", casts, level));
        if (!run_until([&] { return depth_within(level, s.tolerance); }, s.timeout_s))
          return fail(fmt::format("not within {} m of the level {:.3f} m after {} s", s.tolerance, level, s.timeout_s));
        wait_for(s.dwell_s);
        if (stopped) break;
      }
      st.annotate(fmt::format("profile {}: done", casts));
    }
    if (stopped) return fail("stopped before its end (the dashboard's Stop, or a signal)");
    ++r.steps_done;
  }
  r.completed = true;
  r.duration_s = st.now() - t0;
  return r;
}

}  // namespace microrov::station
