#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov simulate`: the open-loop identification experiment or Scenario I / II on the
// nonlinear vehicle (or the paper's transfer functions), written as a telemetry CSV.
void add_simulate(CLI::App& app);

}  // namespace microrov::cli
