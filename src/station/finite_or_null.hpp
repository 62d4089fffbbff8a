// JSON has no NaN or infinity: a value the station does not have is null.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace microrov::station {

inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace microrov::station
