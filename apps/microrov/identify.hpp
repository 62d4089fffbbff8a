#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov identify`: a transfer function, ARX, ARMAX, OE or IV4 model from a telemetry CSV,
// with its continuous form, fit, residual tests and (with --validate) cross-validation.
void add_identify(CLI::App& app);

}  // namespace microrov::cli
