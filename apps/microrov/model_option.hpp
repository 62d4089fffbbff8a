// The plant a subcommand works on: a built-in paper model by name, or the default of an axis.
#pragma once

#include <string>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::cli {

// name empty: the axis's paper model (heave: eq 30, yaw: eq 29). Throws InputError otherwise.
lti::TransferFunction plant_for(const std::string& name, const std::string& axis);

// "heave" or "yaw"; throws InputError naming --axis.
void check_axis(const std::string& axis);

}  // namespace microrov::cli
