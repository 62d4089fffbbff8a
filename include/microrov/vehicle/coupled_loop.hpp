// The vehicle's heave-yaw loop as one 2 x 2 linear system, for robustness analysis: the plant
//   [ z   ]   [ heave(s)    0      ] [ u_heave ]
//   [ psi ] = [ coupled(s)  yaw(s) ] [ u_yaw   ]
// (heave drives yaw through the vertical thruster's reaction torque; nothing drives heave back)
// and the controller the vehicle flies, MimoController without its limits: a PI per axis on the
// errors [z_sp - z, psi_sp - psi] and the heave->yaw feed-forward u_yaw += ff * u_heave.
#pragma once

#include "microrov/lti/state_space.hpp"
#include "microrov/lti/transfer_function.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::vehicle {

struct CoupledModels {
  lti::TransferFunction heave;    // z / u_heave
  lti::TransferFunction yaw;      // psi / u_yaw
  lti::TransferFunction coupled;  // psi / u_heave
};

// Eqs 30, 29 and 17 (or, with armax_coupling, eq 28 for the coupling).
CoupledModels paper_coupled_models(bool armax_coupling = false);

// Outputs [z, psi], inputs [u_heave, u_yaw]; the three models must share one sample time.
lti::StateSpace coupled_plant(const CoupledModels& m);

// Inputs [e_z, e_psi], outputs [u_heave, u_yaw]: continuous PIs kp + ki / s and the feed-forward,
// so the controller matrix is [[C_h, 0], [ff C_h, C_y]].
lti::StateSpace decentralised_pi(PiGains heave, PiGains yaw, double heave_to_yaw_ff = 0.0);

}  // namespace microrov::vehicle
