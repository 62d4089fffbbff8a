#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov robust`: disk margins (loop at a time and multiloop, at the plant input and output) and
// sensitivity peaks of a square MIMO loop read from JSON files, or of the vehicle's coupled
// heave-yaw loop with its decentralised PI pair.
void add_robust(CLI::App& app);

}  // namespace microrov::cli
