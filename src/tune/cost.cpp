#include "microrov/tune/cost.hpp"

#include <stdexcept>

namespace microrov::tune {

Cost parse_cost(const std::string& name) {
  if (name == "itae") return Cost::itae;
  if (name == "iae") return Cost::iae;
  if (name == "ise") return Cost::ise;
  if (name == "itse") return Cost::itse;
  throw std::invalid_argument("unknown cost '" + name + "' (use itae, iae, ise or itse)");
}

const char* to_string(Cost c) {
  switch (c) {
    case Cost::itae: return "itae";
    case Cost::iae: return "iae";
    case Cost::ise: return "ise";
    case Cost::itse: return "itse";
  }
  return "?";
}

}  // namespace microrov::tune
