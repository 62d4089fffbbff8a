#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov fil`: Scenario I or II flown by the vehicle's firmware in the emulator, written as a
// telemetry CSV with the columns of `microrov simulate`.
void add_fil(CLI::App& app);

}  // namespace microrov::cli
