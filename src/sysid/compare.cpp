#include "microrov/sysid/compare.hpp"

#include <cmath>
#include <stdexcept>

namespace microrov::sysid {

double fit_percent(const std::vector<double>& y, const std::vector<double>& yhat) {
  if (y.size() != yhat.size()) throw std::invalid_argument("fit: measured and model outputs differ in length");
  if (y.size() < 2) throw std::invalid_argument("fit: at least 2 samples are needed");
  double mean = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (!std::isfinite(y[k])) throw std::invalid_argument("fit: measured sample " + std::to_string(k) + " is not finite");
    if (!std::isfinite(yhat[k]))
      throw std::invalid_argument("fit: the model output is not finite at sample " + std::to_string(k) + " (an unstable model?)");
    mean += y[k];
  }
  mean /= static_cast<double>(y.size());
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    num += (y[k] - yhat[k]) * (y[k] - yhat[k]);
    den += (y[k] - mean) * (y[k] - mean);
  }
  if (!(den > 0.0)) throw std::invalid_argument("fit: the measured output is constant, so the fit is undefined");
  return 100.0 * (1.0 - std::sqrt(num / den));
}

CompareResult compare(const PolyModel& m, const IdData& data, int horizon, InitialCondition ic) {
  CompareResult r;
  r.horizon = horizon;
  r.yhat = predict(m, data, horizon, ic);
  r.fit_pct = fit_percent(data.y, r.yhat);
  return r;
}

CompareResult compare(const IdTf& m, const IdData& data, int horizon, InitialCondition ic) {
  return compare(to_discrete(m, data.ts), data, horizon, ic);
}

}  // namespace microrov::sysid
