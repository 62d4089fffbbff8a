// Shared pieces of the microrov subcommands: input parsing that names the culprit, and JSON
// conventions of the CLI contract (infinite values as "inf", complex numbers as [re, im]).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "microrov/lti/disk_margin.hpp"
#include "microrov/lti/polynomial.hpp"
#include "microrov/lti/transfer_function.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::cli {

// Bad usage or bad input: the CLI prints the message on one line and exits 2.
struct InputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Numbers separated by spaces and/or commas; what names the option in messages.
std::vector<double> parse_numbers(const std::string& text, const std::string& what);
double parse_number(const std::string& token, const std::string& what);
// "KP,KI" as PI gains; fallback when text is empty.
vehicle::PiGains parse_gains(const std::string& text, const std::string& what, vehicle::PiGains fallback);

// One file from several (a shell pattern such as logs/station-*.csv that matched more than one
// log): the newest by modification time, with a warning on stderr naming it and the count.
// Throws InputError for a file that does not exist.
std::string newest_file(const std::vector<std::string>& files, const std::string& what);

nlohmann::json number(double x);                      // "inf"/"-inf" for infinities
nlohmann::json number(const std::optional<double>& x);  // null when absent
nlohmann::json complex_list(const lti::Roots& r);      // [[re, im], ...]
// A continuous model as identify and reproduce write it: num, den, poles, zeros, dcgain.
nlohmann::json model_json(const lti::TransferFunction& g);
// A disk margin: {alpha, gain_margin_db: [lo, hi], phase_margin_deg, frequency} (frequency null
// when the closed loop is unstable, "inf" when the worst case is approached as w grows).
nlohmann::json disk_margin_json(const lti::DiskMargin& m);

}  // namespace microrov::cli
