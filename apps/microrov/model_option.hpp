// The plant a subcommand works on: a built-in paper model by name, a model identified earlier
// (the JSON `microrov identify --json` prints: its model.continuous), explicit --num/--den, or
// the default of an axis.
#pragma once

#include <optional>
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

// The loop a model's output belongs to, when it is known: a built-in's (paper:heave is heave,
// paper:yaw and paper:coupled-* are yaw) or an identified model's output column (data.output:
// depth_m heave, yaw_rad yaw). None for --num/--den, another column, or a file that cannot be
// read (plant_from reports that).
std::optional<std::string> model_axis(const ModelChoice& m);

// Squares --axis with the model's: without --axis (axis_given false) the model's axis is taken;
// a different --axis throws InputError naming the model, its axis and the way out (--axis, or
// --force-axis, force true, to use the model on the other loop anyway).
void settle_axis(const ModelChoice& m, std::string& axis, bool axis_given, bool force);

}  // namespace microrov::cli
