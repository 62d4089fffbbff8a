// Quality measures of an estimated model as MATLAB's System Identification Toolbox reports them
// (Report.Fit and the fpe/aic functions). V is the loss: the mean squared one-step prediction
// error over the N samples of the criterion; d is the number of estimated parameters.
#pragma once

#include <cstddef>

namespace microrov::sysid {

struct Criteria {
  double loss = 0.0;  // V (MATLAB's LossFcn and MSE for a quadratic criterion)
  double fpe = 0.0;   // V (1 + d/N) / (1 - d/N), Akaike's final prediction error
  double aic = 0.0;   // N log V + 2 d + N (log 2 pi + 1)
  double naic = 0.0;  // log V + 2 d / N, what MATLAB's aic() returns by default
  double aicc = 0.0;  // aic + 2 d (d + 1) / (N - d - 1)
  double bic = 0.0;   // N log V + N (log 2 pi + 1) + d log N
};

// Throws std::invalid_argument unless N > d + 1 and V > 0 is finite. V = 0 (an exact fit) gives
// -inf information criteria, which is what they mean.
Criteria criteria(double loss, std::size_t n, std::size_t d);

}  // namespace microrov::sysid
