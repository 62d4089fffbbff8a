// The performance specifications a design must meet, as the user gives them: the axis picks the
// paper's Section 5 defaults, a TOML file (`--specs F.toml`) replaces any of them, and the
// options --tp, --ts, --os, --gm, --pm replace those. Says where each value came from.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "microrov/control/specs.hpp"

namespace microrov::cli {

struct SpecsChoice {
  std::string file;  // TOML: max_peak_time_s, max_settling_time_s, max_overshoot_pct,
                     // min_gain_margin_db ("inf" or a number), min_phase_margin_deg
  std::optional<double> tp, ts, os, gm, pm;
};

struct ResolvedSpecs {
  control::AxisSpecs specs;
  nlohmann::json json;  // each value and its source: "paper heave defaults", the file, or the option
};

// Throws InputError naming the option, or the file, line and key.
ResolvedSpecs resolve_specs(const SpecsChoice& c, const std::string& axis);

}  // namespace microrov::cli
