#include "model_option.hpp"

#include "cli_support.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::cli {

void check_axis(const std::string& axis) {
  if (axis != "heave" && axis != "yaw") throw InputError("--axis: '" + axis + "' is not one of heave, yaw");
}

lti::TransferFunction plant_for(const std::string& name, const std::string& axis) {
  check_axis(axis);
  if (name.empty()) return axis == "heave" ? vehicle::paper_heave() : vehicle::paper_yaw();
  const auto m = vehicle::find_paper_model(name);
  if (!m) {
    std::string names;
    for (const auto& pm : vehicle::paper_models()) names += (names.empty() ? "" : ", ") + pm.name;
    throw InputError("--model: unknown model '" + name + "' (built-ins: " + names + ")");
  }
  return m->tf;
}

}  // namespace microrov::cli
