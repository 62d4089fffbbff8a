// MATLAB compare's fit: 100 (1 - ||y - yhat|| / ||y - mean(y)||).
#pragma once

#include <cmath>
#include <vector>

namespace microrov::testing {

inline double fit_percent(const std::vector<double>& y, const std::vector<double>& yhat) {
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    num += (y[i] - yhat[i]) * (y[i] - yhat[i]);
    den += (y[i] - mean) * (y[i] - mean);
  }
  return 100.0 * (1.0 - std::sqrt(num / den));
}

}  // namespace microrov::testing
