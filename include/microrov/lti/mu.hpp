// The structured singular value mu of a square complex matrix M for a diagonal perturbation of
// complex scalars, Delta = diag(d1, ..., dm): mu(M) = 1 / min{ max|di| : det(I - M Delta) = 0 }.
// Computed as the D-scaling upper bound inf over positive diagonal D of sigma_max(D M D^-1),
// which equals mu for up to three scalar blocks (Doyle 1982; Packard and Doyle 1993) when the
// infimum is found: exactly for 2 x 2 (closed form), by coordinate descent on the convex function
// of log D otherwise (still an upper bound wherever it stops).
#pragma once

#include <Eigen/Dense>

namespace microrov::lti {

struct MuBound {
  double upper;           // sigma_max(D M D^-1) at the scaling found: an upper bound on mu
  double lower;           // spectral radius of M: a lower bound on mu
  Eigen::VectorXd scaling;  // the diagonal of D (last entry 1); entries capped to 1e-8 ... 1e8
};

MuBound mu_diagonal(const Eigen::MatrixXcd& m);

}  // namespace microrov::lti
