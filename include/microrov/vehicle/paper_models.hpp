// The MicroROV transfer functions exactly as printed in the paper (continuous, input in the
// paper's thrust-command units, output in the paper's depth/yaw units), and the gains it reports.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::vehicle {

struct PaperModel {
  std::string name;         // e.g. "paper:heave"
  std::string description;  // what it relates, and where it is printed
  lti::TransferFunction tf;
  std::string axis;         // the loop of its output: "heave" (depth z) or "yaw" (psi)
};

lti::TransferFunction paper_heave();        // eq 30: z / F_t
lti::TransferFunction paper_yaw();          // eq 29: psi / F_diff
lti::TransferFunction paper_coupled_tf();   // eq 17: psi / F_t (three-pole transfer function)
lti::TransferFunction paper_coupled_armax();// eq 28: psi / F_t (continuous form of the ARMAX(3,2,2,1))

// All built-ins, and lookup by name; std::nullopt for an unknown name.
const std::vector<PaperModel>& paper_models();
std::optional<PaperModel> find_paper_model(const std::string& name);

// PI gains reported in Section 5 (root locus, MPRL) and Section 6 (MPA).
struct PiGains {
  double kp;
  double ki;
};
inline constexpr PiGains paper_heave_mprl{550.0, 120.0};
inline constexpr PiGains paper_heave_mpa{400.0, 104.0};
inline constexpr PiGains paper_yaw_mprl{230.0, 90.0};
inline constexpr PiGains paper_yaw_mpa{270.0, 68.0};

}  // namespace microrov::vehicle
