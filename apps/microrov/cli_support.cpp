#include "cli_support.hpp"

#include <fmt/core.h>

#include <charconv>
#include <filesystem>
#include <iostream>
#include <cmath>

namespace microrov::cli {

double parse_number(const std::string& token, const std::string& what) {
  double v = 0.0;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (!token.empty() && token[0] == '+') ++first;  // from_chars does not take a leading '+'
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last) throw InputError(what + ": '" + token + "' is not a number");
  if (!std::isfinite(v)) throw InputError(what + ": '" + token + "' is not a finite number");
  return v;
}

void check_range(double v, double lo, double hi, const std::string& what, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  if (!std::isfinite(v)) throw InputError(fmt::format("{}: {} is not a finite number", what, v));
  if (v < lo || v > hi) throw InputError(fmt::format("{}: {:g}{} is outside {:g} .. {:g}{}", what, v, u, lo, hi, u));
}

std::vector<double> parse_numbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::string token;
  auto flush = [&] {
    if (!token.empty()) out.push_back(parse_number(token, what));
    token.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == ',' || c == '\t' || c == ';') flush();
    else token.push_back(c);
  }
  flush();
  if (out.empty()) throw InputError(what + ": no coefficients given");
  return out;
}

std::string newest_file(const std::vector<std::string>& files, const std::string& what) {
  namespace fs = std::filesystem;
  if (files.empty()) throw InputError(what + ": a file is required");
  if (files.size() == 1) return files.front();  // its reader names it if it cannot be read
  std::string newest;
  fs::file_time_type newest_time{};
  for (const std::string& f : files) {
    std::error_code ec;
    const fs::file_time_type t = fs::last_write_time(f, ec);
    if (ec) throw InputError(f + ": cannot open for reading");
    if (newest.empty() || t > newest_time) newest = f, newest_time = t;
  }
  std::cerr << "microrov: warning: " << what << ": " << files.size() << " files given (a pattern matched several); using the newest, "
            << newest << " (name one file to choose another)\n";
  return newest;
}

nlohmann::json number(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return nullptr;
  return x;
}

nlohmann::json number(const std::optional<double>& x) { return x ? number(*x) : nlohmann::json(nullptr); }

nlohmann::json complex_list(const lti::Roots& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const lti::Complex& c : r) a.push_back({c.real(), c.imag()});
  return a;
}

nlohmann::json model_json(const lti::TransferFunction& g) {
  return {{"num", g.num()},
          {"den", g.den()},
          {"poles", complex_list(lti::poles(g))},
          {"zeros", complex_list(lti::zeros(g))},
          {"dcgain", number(lti::dcgain(g))}};
}

nlohmann::json disk_margin_json(const lti::DiskMargin& m) {
  return {{"alpha", number(m.alpha)},
          {"gain_margin_db", nlohmann::json::array({number(m.gain_margin_low_db()), number(m.gain_margin_high_db())})},
          {"phase_margin_deg", number(m.phase_margin_deg)},
          {"frequency", number(m.frequency)}};
}

vehicle::PiGains parse_gains(const std::string& text, const std::string& what, vehicle::PiGains fallback) {
  if (text.empty()) return fallback;
  const std::vector<double> k = parse_numbers(text, what);
  if (k.size() != 2) throw InputError(what + ": expected two numbers KP,KI");
  return {k[0], k[1]};
}

}  // namespace microrov::cli
