#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov analyze`: poles, margins and closed-loop step characteristics of a model, optionally
// with a PI controller in the loop.
void add_analyze(CLI::App& app);

}  // namespace microrov::cli
