#include "microrov/vehicle/coupled_loop.hpp"

#include "microrov/lti/transfer_matrix.hpp"

namespace microrov::vehicle {

CoupledModels paper_coupled_models(bool armax_coupling) {
  return {paper_heave(), paper_yaw(), armax_coupling ? paper_coupled_armax() : paper_coupled_tf()};
}

lti::StateSpace coupled_plant(const CoupledModels& m) {
  const lti::TransferFunction zero = lti::TransferFunction::gain(0.0, m.heave.ts());
  return lti::realize({{m.heave, zero}, {m.coupled, m.yaw}});
}

lti::StateSpace decentralised_pi(PiGains heave, PiGains yaw, double heave_to_yaw_ff) {
  // One integrator per axis, as MimoController has: u_heave = kp_h e_z + ki_h x_h, u_yaw = kp_y e_psi +
  // ki_y x_y + ff u_heave. (A separate realisation of ff C_h would add a second integrator of e_z, a
  // closed-loop pole at 0 that the vehicle does not have.)
  const double ff = heave_to_yaw_ff;
  Eigen::MatrixXd c(2, 2), d(2, 2);
  c << heave.ki, 0.0, ff * heave.ki, yaw.ki;
  d << heave.kp, 0.0, ff * heave.kp, yaw.kp;
  return lti::StateSpace(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Identity(2, 2), c, d);
}

}  // namespace microrov::vehicle
