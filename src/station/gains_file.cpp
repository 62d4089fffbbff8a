#include "microrov/station/gains_file.hpp"

#include <fmt/core.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "microrov/station/command_limits.hpp"

#include "microrov/io/read_file.hpp"

namespace microrov::station {

namespace {

struct Form {
  const char* command;  // "microrov tune --json"
  const char* source;   // "tune"
  const char* axis;     // the keys, dotted
  const char* kp;
  const char* ki;
};

constexpr Form tune_form{"microrov tune --json", "tune", "settings.axis", "best.kp", "best.ki"};
constexpr Form design_form{"microrov design --json", "design", "axis", "gains.kp", "gains.ki"};

std::string expected(const Form& f) { return fmt::format("{}, {} and {}", f.axis, f.kp, f.ki); }

std::string what_it_is(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return fmt::format("{} {}", v.type_name(), s);
}

class Reader {
 public:
  Reader(std::string path, const nlohmann::json& root) : path_(std::move(path)), root_(root) {}

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(path_ + ": " + what); }

  // The value at a dotted key; null when a part is missing; fails when a part is not an object.
  const nlohmann::json* find(const std::string& key) const {
    const nlohmann::json* at = &root_;
    std::size_t from = 0;
    while (true) {
      const std::size_t dot = key.find('.', from);
      const std::string part = key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
      if (!at->is_object()) fail(fmt::format("key '{}' must be an object, not {}", key.substr(0, from - 1), what_it_is(*at)));
      const auto it = at->find(part);
      if (it == at->end()) return nullptr;
      at = &*it;
      if (dot == std::string::npos) return at;
      from = dot + 1;
    }
  }

  GainsFile read(const Form& f) const {
    std::string missing;
    int n = 0;
    for (const char* key : {f.axis, f.kp, f.ki})
      if (!find(key)) missing += fmt::format("{}'{}'", n++ ? ", " : "", key);
    if (n)
      fail(fmt::format("key{} {} not found (a `{}` result has {})", n > 1 ? "s" : "", missing, f.command, expected(f)));
    GainsFile g;
    g.source = f.source;
    const nlohmann::json& axis = *find(f.axis);
    if (!axis.is_string() || (axis != "heave" && axis != "yaw"))
      fail(fmt::format("key '{}' must be \"heave\" or \"yaw\", not {}", f.axis, what_it_is(axis)));
    g.axis = axis.get<std::string>();
    g.kp = number(f.kp);
    g.ki = number(f.ki);
    // The vehicle's range for them (HV_KP, ...): refused here, not by the vehicle mid-mission.
    const std::string p = g.axis == "heave" ? "HV_" : "YAW_";
    const std::pair<const char*, std::string> checks[] = {{f.kp, param_error(p + "KP", g.kp)}, {f.ki, param_error(p + "KI", g.ki)}};
    for (const auto& [key, why] : checks)
      if (!why.empty()) fail(fmt::format("key '{}': {}", key, why));
    return g;
  }

 private:
  double number(const char* key) const {
    const nlohmann::json& v = *find(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(fmt::format("key '{}' must be a finite number, not {}", key, what_it_is(v)));
    return v.get<double>();
  }

  std::string path_;
  const nlohmann::json& root_;
};

}  // namespace

GainsFile load_gains_file(const std::string& path) {
  const std::string text = io::read_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
  const Reader r(path, j);
  const std::string either = fmt::format("a `{}` result ({}) or a `{}` one ({})", tune_form.command, expected(tune_form),
                                         design_form.command, expected(design_form));
  if (!j.is_object()) r.fail(fmt::format("expected {}, found {}", either, what_it_is(j)));
  if (j.contains("algorithms") && !j.contains("best"))
    r.fail(fmt::format("a comparison of algorithms (`microrov tune --algorithm all --json`) has no single result: key 'best' not found;"
                       " tune again with one --algorithm"));
  GainsFile g;
  if (j.contains("settings") || j.contains("best")) {
    g = r.read(tune_form);
    if (const nlohmann::json* b = r.find("best.on_bound"); b && b->is_boolean() && b->get<bool>())
      g.warnings.push_back(path + ": the tune's best gains lie on a bound of its search box (best.on_bound): a wider --bounds may do better");
  } else if (j.contains("gains") || j.contains("axis") || j.contains("method")) {
    g = r.read(design_form);
    if (const nlohmann::json* f = r.find("feasible"); f && f->is_boolean() && !f->get<bool>())
      g.warnings.push_back(path + ": the design met no grid point of its specs (feasible = false): these gains only violate them least");
  } else {
    r.fail("expected " + either + ", found none of the keys settings, best, axis, gains");
  }
  return g;
}

}  // namespace microrov::station
