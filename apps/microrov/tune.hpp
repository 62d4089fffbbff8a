#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov tune`: seeded campaigns of MPA or a pagmo peer minimising a step-response cost of the
// PI loop, as the paper's Table 3.
void add_tune(CLI::App& app);

}  // namespace microrov::cli
