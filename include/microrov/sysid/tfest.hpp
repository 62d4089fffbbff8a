// Continuous-time transfer function from sampled data (MATLAB's tfest with time-domain data):
//   y(t_k) = [B(s) / A(s)] u(t_k) + e(t_k),  A(s) = s^np + a1 s^(np-1) + ... + a_np,
//   B(s) = b0 s^nz + ... + b_nz,  nz <= np,
// the input held between samples (zero-order hold, MATLAB's InterSample 'zoh').
#pragma once

#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/id_tf.hpp"
#include "microrov/sysid/predict.hpp"
#include "microrov/sysid/search.hpp"

namespace microrov::sysid {

struct TfestOptions {
  // estimate: np initial conditions (the free response P(s)/A(s), deg P < np) are estimated with
  // the coefficients and counted in d, as MATLAB does; zero: the system starts at rest.
  InitialCondition initial_condition = InitialCondition::estimate;
  int srivc_iterations = 30;
  double srivc_tolerance = 1e-9;  // relative change of the SRIVC parameters that ends the iterations
  // Output-error refinement; max_iterations = 0 keeps the SRIVC estimate (its covariance is
  // still computed, as MATLAB regenerates it with MaxIterations = 0).
  SearchOptions search;
};

// 1. Initial prefilter: the poles of an iv4 [np np 1] model mapped by s = ln(z) / Ts.
// 2. SRIVC (Young and Jakeman): with the current A_j, filter y (first-order hold between samples)
//    and u (zero-order hold) by s^i / A_j(s), build instruments from the simulated noise-free
//    output B_j/A_j u filtered alike, and solve the IV equations for A_{j+1}, B_{j+1}; right
//    half-plane roots are reflected; repeat to convergence. All filters are exact discretisations.
// 3. Gauss-Newton / Levenberg-Marquardt on the simulation error over all samples with exact
//    sensitivities d yhat / d a_i = -s^(np-i) B / A^2 u and d yhat / d b_j = s^(nz-j) / A u (the
//    state of 1/A^2, discretised exactly with the zero-order hold); unstable A is refused.
// Throws DataError for bad data or too few samples and std::invalid_argument for orders outside
// 1 <= np, 0 <= nz <= np.
IdTf tfest(const IdData& data, int np, int nz, const TfestOptions& opt = {});
// MATLAB's default number of zeros, np - 1.
inline IdTf tfest(const IdData& data, int np) { return tfest(data, np, np - 1); }

}  // namespace microrov::sysid
