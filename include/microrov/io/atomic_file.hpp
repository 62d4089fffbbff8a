// Results and logs are never lost: a file is written beside its destination, flushed, and renamed
// into place, so a reader sees the old file or the whole new one, never a torn one.
#pragma once

#include <string>

namespace microrov::io {

// Writes text to path via path.tmp, flush and rename; throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace microrov::io
