#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov flash`: the firmware image written to the vehicle's ATmega328P by avrdude (through
// Optiboot or an ISP programmer) and verified, refused before avrdude runs when over the budget.
void add_flash(CLI::App& app);

}  // namespace microrov::cli
