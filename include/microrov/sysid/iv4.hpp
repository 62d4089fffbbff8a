// Instrumental-variable estimates of an ARX structure (MATLAB's iv4): consistent when the
// equation error is coloured, where least squares (arx) is biased.
#pragma once

#include "microrov/sysid/arx.hpp"

namespace microrov::sysid {

// Ljung's four stages (System Identification, 1999, section 15.3):
//  1. arx by least squares;
//  2. IV with instruments x = (B1/A1) u simulated from stage 1 (A1 stabilised);
//  3. an AR model L(q) of order na + sum(nb) fitted to the stage-2 equation error;
//  4. IV again on data and stage-2 instruments all prefiltered by L.
// Covariance: the IV sandwich lambda (Z'Phi)^-1 (Z'Z) (Phi'Z)^-1 on the filtered data.
PolyModel iv4(const IdData& data, const ArxOrders& orders);

}  // namespace microrov::sysid
