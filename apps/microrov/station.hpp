#pragma once

#include <CLI/CLI.hpp>

namespace microrov::cli {

// `microrov station`: the ground station on a serial port, the emulated firmware or the native
// simulator; telemetry logs, missions, gains, and the relay for other MAVLink tools.
void add_station(CLI::App& app);

}  // namespace microrov::cli
