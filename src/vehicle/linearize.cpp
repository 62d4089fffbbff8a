#include "microrov/vehicle/linearize.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "microrov/lti/minreal.hpp"

namespace microrov::vehicle {

namespace {

constexpr int n_states = 8;
using Vec = std::array<double, n_states>;

Vec to_vec(const State& s) { return {s.z, s.w, s.psi, s.r, s.tether, s.thrust_vertical, s.thrust_left, s.thrust_right}; }
State to_state(const Vec& v) { return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]}; }

lti::TransferFunction siso(const lti::StateSpace& s, int in, int out) {
  const lti::StateSpace one(s.a, s.b.col(in), s.c.row(out), s.d.block(out, in, 1, 1), 0.0);
  // Finite differences leave ~1e-9 relative errors: cancel pole/zero pairs that close.
  return lti::minreal(lti::ss2tf(one), 1e-5);
}

}  // namespace

LinearModels linearize(const VehicleParams& p, double z0) {
  const Trim t = trim(p, z0);
  const State x0 = t.state;
  const Commands u0 = mix(t.u_heave, 0.0);
  if (std::abs(u0.vertical) <= p.vertical.dead_band_units)
    throw std::invalid_argument("linearize: the trim command sits in the vertical thruster's dead band");
  // The rear pair rests at zero command: its dead band is crossed at once by a differential
  // command, so linearise its thrust map on the forward branch.
  VehicleParams lp = p;
  lp.rear.dead_band_units = 0.0;

  Eigen::MatrixXd a(n_states, n_states), b(n_states, 2);
  const Vec xv = to_vec(x0);
  for (int j = 0; j < n_states; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(xv[static_cast<std::size_t>(j)]));
    Vec xp = xv, xm = xv;
    xp[static_cast<std::size_t>(j)] += h;
    xm[static_cast<std::size_t>(j)] -= h;
    const Vec fp = to_vec(derivative(lp, to_state(xp), u0)), fm = to_vec(derivative(lp, to_state(xm), u0));
    for (int i = 0; i < n_states; ++i) a(i, j) = (fp[static_cast<std::size_t>(i)] - fm[static_cast<std::size_t>(i)]) / (2 * h);
  }
  // Inputs: u_heave on the vertical thruster, u_yaw mixed differentially (mix()).
  for (int k = 0; k < 2; ++k) {
    const double h = 1e-4;
    Commands up = u0, um = u0;
    if (k == 0) {
      up.vertical += h;
      um.vertical -= h;
    } else {
      up = mix(u0.vertical, h);
      um = mix(u0.vertical, -h);
    }
    const Vec fp = to_vec(derivative(lp, x0, up)), fm = to_vec(derivative(lp, x0, um));
    for (int i = 0; i < n_states; ++i) b(i, k) = (fp[static_cast<std::size_t>(i)] - fm[static_cast<std::size_t>(i)]) / (2 * h);
  }
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, n_states);
  c(0, 0) = 1.0;  // depth
  c(1, 2) = 1.0;  // yaw
  const lti::StateSpace sys(a, b, c, Eigen::MatrixXd::Zero(2, 2), 0.0);
  return {x0, u0, sys, siso(sys, 0, 0), siso(sys, 1, 1), siso(sys, 0, 1)};
}

}  // namespace microrov::vehicle
