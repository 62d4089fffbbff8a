// Small-signal models of the nonlinear vehicle about a trimmed depth (eqs 14-16): the transfer
// functions from the paper's two inputs to depth and yaw, in the paper's input units.
#pragma once

#include "microrov/lti/state_space.hpp"
#include "microrov/lti/transfer_function.hpp"
#include "microrov/vehicle/dynamics.hpp"

namespace microrov::vehicle {

struct LinearModels {
  State operating_point;
  Commands trim_commands;
  lti::StateSpace system;          // inputs u_heave, u_yaw; outputs depth, yaw
  lti::TransferFunction heave;     // z / u_heave      (cf. eq 30)
  lti::TransferFunction yaw;       // psi / u_yaw      (cf. eq 29)
  lti::TransferFunction coupled;   // psi / u_heave    (cf. eq 17)
};

// Jacobians by central differences about trim(p, z0); the transfer functions are minimal
// (modes that an input does not reach are cancelled). Throws if the trim command sits in a
// thruster's dead band (no small-signal authority there).
LinearModels linearize(const VehicleParams& p, double z0);

}  // namespace microrov::vehicle
