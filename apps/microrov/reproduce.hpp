#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov reproduce`: the paper's workflow end to end on the built-in vehicle, written as
// results.json, report.md, report.html, figures and the data behind them.
void add_reproduce(CLI::App& app);

}  // namespace microrov::cli
