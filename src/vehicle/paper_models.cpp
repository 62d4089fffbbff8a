#include "microrov/vehicle/paper_models.hpp"

namespace microrov::vehicle {

using lti::TransferFunction;

TransferFunction paper_heave() { return TransferFunction({0.001124, 0.0007853}, {1.0, 0.4956, 0.1273}); }

TransferFunction paper_yaw() { return TransferFunction({6.653e-5, 0.01068}, {1.0, 1.563, 0.3512}); }

TransferFunction paper_coupled_tf() { return TransferFunction({0.01009}, {1.0, 3.475, 8.936, 3.483}); }

TransferFunction paper_coupled_armax() {
  return TransferFunction({-7.394e-05, -0.003232, 0.0734}, {1.0, 27.06, 62.66, 24.94});
}

const std::vector<PaperModel>& paper_models() {
  static const std::vector<PaperModel> models{
      {"paper:heave", "depth z / vertical thrust F_t, eq 30", paper_heave(), "heave"},
      {"paper:yaw", "yaw psi / differential thrust F_diff, eq 29", paper_yaw(), "yaw"},
      {"paper:coupled-tf", "yaw psi / vertical thrust F_t, transfer-function model, eq 17", paper_coupled_tf(), "yaw"},
      {"paper:coupled-armax", "yaw psi / vertical thrust F_t, ARMAX(3,2,2,1) in continuous form, eq 28",
       paper_coupled_armax(), "yaw"},
  };
  return models;
}

std::optional<PaperModel> find_paper_model(const std::string& name) {
  for (const PaperModel& m : paper_models())
    if (m.name == name) return m;
  return std::nullopt;
}

}  // namespace microrov::vehicle
