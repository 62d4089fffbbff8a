// Simulation and k-step-ahead prediction of an identified polynomial model (MATLAB's sim,
// predict and pe).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/poly_model.hpp"

namespace microrov::sysid {

// InitialCondition::estimate chooses the predictor's initial state by least squares to best fit
// the measured output (MATLAB's 'estimate'); zero takes the signals before the record as zero.

// MATLAB's Inf horizon: pure simulation from the inputs.
inline constexpr int infinite_horizon = std::numeric_limits<int>::max();

// Response to the inputs from rest: y = sum_i B_i / (A F_i) u_i.
std::vector<double> simulate(const PolyModel& m, const std::vector<std::vector<double>>& u);

// yhat(t | t - K): the prediction of y(t) from outputs up to t - K and inputs up to t. With
// G = B/(A F) and H = C/A, and H_K the first K terms of H's impulse response,
//   yhat = H_K H^-1 G u + (1 - H_K H^-1) y   (Ljung 1999, section 3.2).
// K = infinite_horizon (or K >= N) is simulation. Throws std::invalid_argument for K < 1 or data
// whose inputs do not match the model.
std::vector<double> predict(const PolyModel& m, const IdData& data, int horizon,
                            InitialCondition ic = InitialCondition::estimate);

// One-step prediction errors y - yhat(t | t-1): the residuals resid analyses (MATLAB's pe).
std::vector<double> prediction_errors(const PolyModel& m, const IdData& data,
                                      InitialCondition ic = InitialCondition::estimate);

}  // namespace microrov::sysid
