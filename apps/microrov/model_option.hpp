// The plant a subcommand works on: a built-in paper model by name, a model identified earlier
// (the JSON `microrov identify --json` prints: its model.continuous), explicit --num/--den, or
// the default of an axis.
#pragma once

#include <string>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::cli {

struct ModelChoice {
  std::string model;     // "paper:..." or a path ending in .json; empty: the axis's paper model
  std::string num, den;  // coefficients, descending powers of s (of z with ts > 0)
  double ts = 0.0;
  bool num_given = false, den_given = false;  // an empty --num "" is given, and an error
};

// The model named or given; throws InputError naming the option at fault, or when none is given.
lti::TransferFunction plant_from(const ModelChoice& m);
// As plant_from, with the axis's paper model when nothing is given.
lti::TransferFunction plant_for(const ModelChoice& m, const std::string& axis);
std::string describe(const ModelChoice& m, const std::string& axis);

// "heave" or "yaw"; throws InputError naming --axis.
void check_axis(const std::string& axis);

}  // namespace microrov::cli
