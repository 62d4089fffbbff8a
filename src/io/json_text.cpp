#include "microrov/io/json_text.hpp"

namespace microrov::io {

std::string json_text(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace microrov::io
