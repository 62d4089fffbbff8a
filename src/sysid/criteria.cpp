#include "microrov/sysid/criteria.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace microrov::sysid {

Criteria criteria(double loss, std::size_t n_samples, std::size_t d_params) {
  if (!(loss >= 0.0) || !std::isfinite(loss)) throw std::invalid_argument("criteria: the loss must be finite and >= 0");
  if (n_samples < d_params + 2) throw std::invalid_argument("criteria: need more samples than parameters + 1");
  const auto n = static_cast<double>(n_samples), d = static_cast<double>(d_params);
  Criteria c;
  c.loss = loss;
  c.fpe = loss * (1.0 + d / n) / (1.0 - d / n);
  const double log_v = loss > 0.0 ? std::log(loss) : -std::numeric_limits<double>::infinity();
  const double constant = n * (std::log(2.0 * M_PI) + 1.0);
  c.aic = n * log_v + 2.0 * d + constant;
  c.naic = log_v + 2.0 * d / n;
  c.aicc = c.aic + 2.0 * d * (d + 1.0) / (n - d - 1.0);
  c.bic = n * log_v + constant + d * std::log(n);
  return c;
}

}  // namespace microrov::sysid
