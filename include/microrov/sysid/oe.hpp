// Output-error model by the prediction-error method (MATLAB's oe):
//   y(t) = [B(q) / F(q)] u(t - nk) + e(t),
// whose one-step prediction is the simulation, so the criterion is the simulation error.
#pragma once

#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/poly_model.hpp"
#include "microrov/sysid/predict.hpp"
#include "microrov/sysid/search.hpp"

namespace microrov::sysid {

// MATLAB's [nb nf nk]; single input.
struct OeOrders {
  int nb = 1;
  int nf = 1;
  int nk = 1;
};

// With InitialCondition::estimate, max(nf, nb + nk - 1) initial conditions are estimated
// jointly with B and F. Start: iv4 [nf nb nk] with F stabilised (least squares if iv4 fails); then Gauss-Newton /
// Levenberg-Marquardt on the simulation error over all samples, with the exact gradients
//   d yhat/d b_k = u(t-nk-k+1)/F,  d yhat/d f_k = -yhat(t-k)/F.
// Steps that would make F unstable are shortened. Covariance lambda (Psi' Psi)^-1 (the part of
// B and F).
PolyModel oe(const IdData& data, const OeOrders& orders, const PemOptions& opt = {});

}  // namespace microrov::sysid
