#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov design --method mprl`: the multi-parameter root-locus PI design of Section 5.
void add_design(CLI::App& app);

}  // namespace microrov::cli
