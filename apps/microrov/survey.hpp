#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov survey`: the survey product (CSV of t, x, y, depth, turbidity; the binned profile;
// profile and track figures) from a `microrov station` log.
void add_survey(CLI::App& app);

}  // namespace microrov::cli
