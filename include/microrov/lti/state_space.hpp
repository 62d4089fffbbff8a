// State-space model x' = A x + B u, y = C x + D u (continuous), or x[k+1] = A x[k] + B u[k],
// y[k] = C x[k] + D u[k] (discrete, sample time ts > 0).
#pragma once

#include <Eigen/Dense>

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

struct StateSpace {
  Eigen::MatrixXd a, b, c, d;
  double ts = 0.0;

  // Checks dimensions and finiteness; throws std::invalid_argument naming the offending matrix.
  StateSpace(Eigen::MatrixXd a, Eigen::MatrixXd b, Eigen::MatrixXd c, Eigen::MatrixXd d, double ts = 0.0);

  Eigen::Index order() const { return a.rows(); }
  Eigen::Index inputs() const { return b.cols(); }
  Eigen::Index outputs() const { return c.rows(); }
  bool is_discrete() const { return ts > 0.0; }
};

// Eigenvalues of A (MATLAB's pole of a state-space model), and whether they are all in the open
// left half-plane (continuous) or strictly inside the unit circle (discrete).
Eigen::VectorXcd poles(const StateSpace& sys);
bool is_stable(const StateSpace& sys);
bool is_stable(const Eigen::VectorXcd& poles, bool discrete);  // the same test on poles already found

// Controllable canonical realisation, the one MATLAB's tf2ss returns. Needs a proper model.
StateSpace tf2ss(const TransferFunction& sys);

// SISO transfer function of a state-space model: num = det(sI - A + BC) + (D - 1) det(sI - A).
TransferFunction ss2tf(const StateSpace& sys);

}  // namespace microrov::lti
