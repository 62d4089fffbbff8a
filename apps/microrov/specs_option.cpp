#include "specs_option.hpp"

#include <cmath>
#include <fmt/core.h>

#include <toml++/toml.h>

#include "cli_support.hpp"
#include "microrov/io/read_file.hpp"

namespace microrov::cli {

namespace {

struct Field {
  const char* key;
  const char* option;
  double control::AxisSpecs::*member;
  bool upper;  // an upper limit (times, overshoot) or a lower one (margins)
};

constexpr Field fields[] = {
    {"max_peak_time_s", "--tp", &control::AxisSpecs::max_peak_time_s, true},
    {"max_settling_time_s", "--ts", &control::AxisSpecs::max_settling_time_s, true},
    {"max_overshoot_pct", "--os", &control::AxisSpecs::max_overshoot_pct, true},
    {"min_gain_margin_db", "--gm", &control::AxisSpecs::min_gain_margin_db, false},
    {"min_phase_margin_deg", "--pm", &control::AxisSpecs::min_phase_margin_deg, false},
};

// Times and overshoot must be positive; a gain margin 0 or more dB (inf: none may exist); a phase
// margin from 0 to 180 degrees.
std::string check_value(const Field& f, double v) {
  const std::string key = f.key;
  if (std::isnan(v)) return "is not a number";
  if (f.upper && !(v > 0.0 && std::isfinite(v))) return "must be a positive number";
  if (key == "min_gain_margin_db" && !(v >= 0.0)) return "must be 0 or more dB, or inf";
  if (key == "min_phase_margin_deg" && !(v >= 0.0 && v < 180.0)) return "must be from 0 to 180 degrees";
  return "";
}

double from_file(const toml::node& n, const Field& f, const std::string& path) {
  const auto line = n.source().begin.line;
  if (const auto* s = n.as_string()) {
    if (std::string(f.key) == "min_gain_margin_db" && s->get() == "inf") return control::infinite_margin_db;
    throw InputError(fmt::format("{}:{}: {} must be a number{}", path, line, f.key, std::string(f.key) == "min_gain_margin_db" ? " or \"inf\"" : ""));
  }
  const std::optional<double> v = n.value<double>();
  if (!v || !(n.is_integer() || n.is_floating_point())) throw InputError(fmt::format("{}:{}: {} must be a number", path, line, f.key));
  const std::string bad = check_value(f, *v);
  if (!bad.empty()) throw InputError(fmt::format("{}:{}: {} {}", path, line, f.key, bad));
  return std::isinf(*v) ? control::infinite_margin_db : *v;
}

nlohmann::json value_json(double v) { return v >= control::infinite_margin_db ? nlohmann::json("inf") : nlohmann::json(v); }

}  // namespace

ResolvedSpecs resolve_specs(const SpecsChoice& c, const std::string& axis) {
  ResolvedSpecs r;
  r.specs = axis == "yaw" ? control::yaw_specs : control::heave_specs;
  const std::string defaults = "paper " + axis + " defaults (Section 5)";
  std::string source[std::size(fields)];
  for (auto& s : source) s = defaults;
  if (!c.file.empty()) {
    std::string text;
    try {
      text = io::read_file(c.file);  // a directory is named, not parsed as an empty table
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    toml::table t;
    try {
      t = toml::parse(text, c.file);
    } catch (const toml::parse_error& e) {
      throw InputError(fmt::format("{}:{}: {}", c.file, e.source().begin.line, e.description()));
    }
    const toml::table* specs = t.get_as<toml::table>("specs");
    const toml::table& table = specs ? *specs : t;
    for (const auto& [k, node] : table) {
      if (!specs && k.str() == "specs") continue;
      bool known = false;
      for (std::size_t i = 0; i < std::size(fields); ++i) {
        if (k.str() != fields[i].key) continue;
        r.specs.*fields[i].member = from_file(node, fields[i], c.file);
        source[i] = c.file;
        known = true;
      }
      if (!known)
        throw InputError(fmt::format("{}:{}: unknown key '{}' (expected max_peak_time_s, max_settling_time_s, max_overshoot_pct, "
                                     "min_gain_margin_db, min_phase_margin_deg)",
                                     c.file, node.source().begin.line, std::string(k.str())));
    }
  }
  const std::optional<double> given[] = {c.tp, c.ts, c.os, c.gm, c.pm};
  for (std::size_t i = 0; i < std::size(fields); ++i) {
    if (!given[i]) continue;
    const std::string bad = check_value(fields[i], *given[i]);
    if (!bad.empty()) throw InputError(std::string(fields[i].option) + ": " + bad);
    r.specs.*fields[i].member = std::isinf(*given[i]) ? control::infinite_margin_db : *given[i];
    source[i] = fields[i].option;
  }
  r.json = nlohmann::json::object();
  for (std::size_t i = 0; i < std::size(fields); ++i)
    r.json[fields[i].key] = {{"value", value_json(r.specs.*fields[i].member)}, {"source", source[i]}};
  r.json["phase_margin_rule"] = fmt::format("{:g} deg on at least one axis (Section 5; checked by reproduce for the pair)", control::min_phase_margin_deg);
  return r;
}

}  // namespace microrov::cli
