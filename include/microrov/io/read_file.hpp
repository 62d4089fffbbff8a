// Reading a whole file named by the user (a CSV, a vehicle TOML, a model JSON): every failure is
// one message naming the file, never a stream's own words.
#pragma once

#include <string>

namespace microrov::io {

// The file's bytes. Throws std::runtime_error "path: cannot open for reading" (plus the reason
// unless the file does not exist), "path: is a directory, not a file", "path: not a regular
// file" (a device or a pipe, which may never end) or "path: read failed: <reason>".
std::string read_file(const std::string& path);

}  // namespace microrov::io
