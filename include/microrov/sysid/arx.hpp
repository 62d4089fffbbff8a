// ARX model by linear least squares (MATLAB's arx):
//   A(q) y(t) = sum_i B_i(q) u_i(t - nk_i) + e(t)
// solved by a QR factorisation of [Phi | Y], never the normal equations.
#pragma once

#include <vector>

#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/poly_model.hpp"

namespace microrov::sysid {

// MATLAB's [na nb nk]: na poles, nb coefficients of B (order nb - 1), nk samples of delay.
struct ArxOrders {
  int na = 0;
  std::vector<int> nb;  // one per input
  std::vector<int> nk;  // one per input
  ArxOrders() = default;
  ArxOrders(int na_, int nb_, int nk_) : na(na_), nb{nb_}, nk{nk_} {}
  ArxOrders(int na_, std::vector<int> nb_, std::vector<int> nk_) : na(na_), nb(std::move(nb_)), nk(std::move(nk_)) {}
};

// The regression runs over t = n0 .. N-1 with n0 = max(na, nk + nb - 1); the first n0 samples
// are the initial conditions. Covariance lambda (Phi' Phi)^-1 with lambda = RSS / (N - n0 - d).
// Throws DataError for too few samples and for regressors that are linearly dependent (input not
// persistently exciting), naming the parameter.
PolyModel arx(const IdData& data, const ArxOrders& orders);

}  // namespace microrov::sysid
