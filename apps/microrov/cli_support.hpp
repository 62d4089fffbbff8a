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
// A span of time, a rate or a count from the command line: finite and within lo .. hi, else
// InputError naming the option ("--duration: 1e+308 s is outside 0 .. 604800 s").
void check_range(double v, double lo, double hi, const std::string& what, const std::string& unit = "");
// The stated maxima of the spans of time (docs/cli.md, "Bounds"): beyond them is a slip of the
// keyboard, and the command would run on for it.
constexpr double max_station_run_s = 604800.0;  // station --duration: a week
constexpr double max_simulated_s = 86400.0;     // simulate and fil --duration: a day of vehicle time
constexpr double max_horizon_s = 3600.0;        // a step response's horizon (tune, analyze, reproduce)
constexpr double max_steps = 1e6;               // time steps of one step response (tune's --horizon / --dt)
constexpr double max_count = 10000;             // optimiser runs, agents and iterations (tune, reproduce)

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
