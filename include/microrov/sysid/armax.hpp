// ARMAX model by the prediction-error method (MATLAB's armax):
//   A(q) y(t) = sum_i B_i(q) u_i(t - nk_i) + C(q) e(t).
#pragma once

#include <vector>

#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/poly_model.hpp"
#include "microrov/sysid/search.hpp"

namespace microrov::sysid {

// MATLAB's [na nb nc nk].
struct ArmaxOrders {
  int na = 0;
  std::vector<int> nb;  // one per input
  int nc = 0;
  std::vector<int> nk;  // one per input
  ArmaxOrders() = default;
  ArmaxOrders(int na_, int nb_, int nc_, int nk_) : na(na_), nb{nb_}, nc(nc_), nk{nk_} {}
  ArmaxOrders(int na_, std::vector<int> nb_, int nc_, std::vector<int> nk_)
      : na(na_), nb(std::move(nb_)), nc(nc_), nk(std::move(nk_)) {}
};

// The non-iterative start (MATLAB's four-stage LS-IV):
//  1. arx [na nb nk] by least squares, A stabilised by reflecting its roots;
//  2. IV estimate of A and B with instruments simulated from stage 1;
//  3. the equation error v = A y - B u and a long AR model of it, of order
//     floor(min(na + sum(nb) + 4 nc, N/3)), whose residuals estimate the innovations e;
//  4. C by least squares of v(t) - e(t) on e(t-1) .. e(t-nc), stabilised by reflection.
PolyModel armax_initial(const IdData& data, const ArmaxOrders& orders);

// The start above, then minimisation of the mean squared one-step prediction error
//   eps(t) = [A(q) y(t) - B(q) u(t)] / C(q)
// over t = n0 .. N-1 (n0 = max(na, nk + nb - 1)) by Gauss-Newton with Levenberg-Marquardt
// fallback; the gradient is the regressor filtered by 1/C. C is kept stable by reflecting any
// root that leaves the unit circle. With InitialCondition::estimate (the default) the nc initial
// conditions of the 1/C recursion are estimated with the parameters: a lightly damped C makes
// the start-up transient of a zero start large enough to bias the estimate by several standard
// deviations. zero: eps before n0 is taken as 0. Covariance lambda (Psi' Psi)^-1 (its block of
// A, B and C).
PolyModel armax(const IdData& data, const ArmaxOrders& orders, const PemOptions& opt = {});

}  // namespace microrov::sysid
