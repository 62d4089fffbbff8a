// JSON as the project writes it (sidecars, results, the dashboard's state, --json output). Text
// that came from outside (the vehicle's messages and parameter names, file and column names) is
// bytes, not always UTF-8: a byte that is not valid UTF-8 is written as U+FFFD, so one cut
// character never costs a whole document.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace microrov::io {

// j.dump(indent) with invalid UTF-8 replaced; indent < 0 gives one line.
std::string json_text(const nlohmann::json& j, int indent = 2);

}  // namespace microrov::io
