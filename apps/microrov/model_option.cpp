#include "model_option.hpp"

#include <fmt/core.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "microrov/io/read_file.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::cli {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::vector<double> coefficients(const nlohmann::json& j, const std::string& path, const std::string& file) {
  if (!j.is_array() || j.empty()) throw InputError(file + ": " + path + " must be a non-empty array of numbers");
  std::vector<double> v;
  for (const auto& x : j) {
    if (!x.is_number()) throw InputError(file + ": " + path + " holds a value that is not a number");
    v.push_back(x.get<double>());
  }
  return v;
}

// A coefficient this many times the leading one of the denominator is no physical model: the
// analysis of the loop would overflow to Inf and fail far from the file.
constexpr double max_coefficient_ratio = 1e100;

void check_scale(const std::vector<double>& c, double lead, const std::string& path, const std::string& file) {
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!(std::abs(c[i] / lead) <= max_coefficient_ratio))
      throw InputError(fmt::format("{}: {}[{}] = {:g} is beyond {:g} times the leading coefficient of the denominator ({:g}): "
                                   "no physical model, and its analysis would overflow",
                                   file, path, i, c[i], max_coefficient_ratio, lead));
}

lti::TransferFunction from_identified(const std::string& path) {
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--model: ") + e.what());
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a syntax error or a number beyond a double
    throw InputError(path + ": not JSON (" + std::string(e.what()) + ")");
  }
  const nlohmann::json* c = nullptr;
  if (j.contains("model") && j["model"].contains("continuous")) c = &j["model"]["continuous"];
  if (!c || !c->contains("num") || !c->contains("den"))
    throw InputError(path + ": no model.continuous.num/den (write it with microrov identify --json)");
  const std::vector<double> num = coefficients((*c)["num"], "model.continuous.num", path);
  const std::vector<double> den = coefficients((*c)["den"], "model.continuous.den", path);
  if (den.front() == 0.0) throw InputError(path + ": model.continuous.den has a zero leading coefficient");
  check_scale(num, den.front(), "model.continuous.num", path);
  check_scale(den, den.front(), "model.continuous.den", path);
  lti::TransferFunction g(num, den);
  if (!g.is_proper()) throw InputError(path + ": the identified model is improper");
  // A dead time (nk > 1, or poles at z = 0) is part of the model: dropping it would change every
  // margin and response computed from it.
  if (c->contains("iodelay") && (*c)["iodelay"].is_number() && (*c)["iodelay"].get<double>() != 0.0)
    throw InputError(path + ": the identified model has a dead time of " + fmt::format("{:g}", (*c)["iodelay"].get<double>()) +
                     " s (model.continuous.iodelay), which analyze, tune and design cannot represent; identify with nk = 1,"
                     " or approximate the delay and give --num/--den");
  return g;
}

}  // namespace

void check_axis(const std::string& axis) {
  if (axis != "heave" && axis != "yaw") throw InputError("--axis: '" + axis + "' is not one of heave, yaw");
}

std::optional<std::string> model_axis(const ModelChoice& m) {
  if (m.num_given || m.den_given || !m.num.empty() || !m.den.empty() || m.model.empty()) return std::nullopt;
  if (!ends_with(m.model, ".json")) {
    const auto pm = vehicle::find_paper_model(m.model);
    if (!pm || pm->axis.empty()) return std::nullopt;
    return pm->axis;
  }
  std::string text;
  try {
    text = io::read_file(m.model);
  } catch (const std::runtime_error&) {
    return std::nullopt;  // from_identified says why
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("data") || !j["data"].is_object()) return std::nullopt;
  const auto out = j["data"].find("output");
  if (out == j["data"].end() || !out->is_string()) return std::nullopt;
  if (*out == "depth_m") return std::string("heave");
  if (*out == "yaw_rad") return std::string("yaw");
  return std::nullopt;
}

void settle_axis(const ModelChoice& m, std::string& axis, bool axis_given, bool force) {
  check_axis(axis);
  const std::optional<std::string> of_model = model_axis(m);
  if (!of_model || *of_model == axis) return;
  if (!axis_given) {
    axis = *of_model;
    return;
  }
  if (force) return;
  const std::string why = ends_with(m.model, ".json") ? fmt::format("its output is {} (data.output)", *of_model == "heave" ? "depth_m" : "yaw_rad")
                                                      : vehicle::find_paper_model(m.model)->description;
  throw InputError(fmt::format("--model {} is a {} model ({}) but --axis is {}: give --axis {}, or --force-axis to use it on the {} loop anyway",
                               m.model, *of_model, why, axis, *of_model, axis));
}

lti::TransferFunction plant_from(const ModelChoice& m) {
  const bool num = m.num_given || !m.num.empty(), den = m.den_given || !m.den.empty();
  if (num || den) {
    if (!m.model.empty()) throw InputError("give either --model or --num/--den, not both");
    if (!num || !den) throw InputError("give --model NAME, or both --num and --den");
    const std::vector<double> n = parse_numbers(m.num, "--num"), d = parse_numbers(m.den, "--den");
    if (d.front() == 0.0) throw InputError("--den: leading coefficient is zero");
    if (m.ts < 0.0) throw InputError("--ts: sample time must be >= 0");
    lti::TransferFunction g(n, d, m.ts);
    if (!g.is_proper()) throw InputError("--num/--den: model is improper (numerator degree exceeds denominator degree)");
    return g;
  }
  if (m.model.empty()) throw InputError("give --model NAME, or both --num and --den");
  if (ends_with(m.model, ".json")) return from_identified(m.model);
  const auto pm = vehicle::find_paper_model(m.model);
  if (!pm) {
    std::string names;
    for (const auto& p : vehicle::paper_models()) names += (names.empty() ? "" : ", ") + p.name;
    throw InputError("--model: unknown model '" + m.model + "' (built-ins: " + names + ", or an identified model's .json)");
  }
  return pm->tf;
}

lti::TransferFunction plant_for(const ModelChoice& m, const std::string& axis) {
  check_axis(axis);
  const bool given = !m.model.empty() || m.num_given || m.den_given || !m.num.empty() || !m.den.empty();
  if (!given) return axis == "heave" ? vehicle::paper_heave() : vehicle::paper_yaw();
  const lti::TransferFunction g = plant_from(m);
  if (g.is_discrete()) throw InputError("--ts: tuning needs a continuous plant");
  return g;
}

std::string describe(const ModelChoice& m, const std::string& axis) {
  if (!m.num.empty()) return "custom";
  if (!m.model.empty()) return m.model;
  return axis == "heave" ? "paper:heave" : "paper:yaw";
}

}  // namespace microrov::cli
