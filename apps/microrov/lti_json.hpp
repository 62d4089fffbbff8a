// Linear models read from JSON files for `microrov robust`: a state space
//   {"A": [[..]], "B": [[..]], "C": [[..]], "D": [[..]], "ts": 0}
// (0 states: "A": [], "B": [], "C": [] and the sizes from D), a transfer matrix
//   {"tf": [[{"num": [..], "den": [..]}, ..], ..], "ts": 0}
// realised minimally, or, for a controller, a diagonal continuous PI
//   {"pi": [{"kp": .., "ki": ..}, ..]}.
// Every error is an InputError naming the file and the field at fault.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "microrov/lti/state_space.hpp"

namespace microrov::cli {

struct LtiFile {
  lti::StateSpace model;
  std::string form;          // "state_space", "transfer_matrix" or "pi"
  nlohmann::json pi;         // the PI form's [{kp, ki}, ..]; null otherwise
};

// allow_pi: the PI form is accepted (controllers).
LtiFile read_lti_json(const std::string& path, bool allow_pi);

}  // namespace microrov::cli
