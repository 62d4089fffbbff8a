// Model output against measured output, as MATLAB's compare and goodnessOfFit('NRMSE').
#pragma once

#include <vector>

#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/id_tf.hpp"
#include "microrov/sysid/poly_model.hpp"
#include "microrov/sysid/predict.hpp"

namespace microrov::sysid {

// fit = 100 (1 - |y - yhat| / |y - mean(y)|) in percent: 100 is a perfect match, 0 no better than
// the mean, negative worse. Throws std::invalid_argument for different lengths, fewer than 2
// samples, non-finite values or a constant y (the fit is then undefined).
double fit_percent(const std::vector<double>& y, const std::vector<double>& yhat);

struct CompareResult {
  std::vector<double> yhat;
  double fit_pct = 0.0;
  int horizon = infinite_horizon;
};

// MATLAB's compare(data, model, K): K = infinite_horizon (its default) compares the simulated
// output, a finite K the K-step-ahead prediction; initial conditions are estimated by default.
CompareResult compare(const PolyModel& m, const IdData& data, int horizon = infinite_horizon,
                      InitialCondition ic = InitialCondition::estimate);
// A continuous model is simulated with the data's zero-order-hold input (its exact
// discretisation at the data's sample time); its noise model is 1, so every horizon is the same.
CompareResult compare(const IdTf& m, const IdData& data, int horizon = infinite_horizon,
                      InitialCondition ic = InitialCondition::estimate);

}  // namespace microrov::sysid
