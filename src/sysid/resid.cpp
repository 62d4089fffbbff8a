#include "microrov/sysid/resid.hpp"

#include <cmath>
#include <stdexcept>

#include "microrov/sysid/predict.hpp"

namespace microrov::sysid {

namespace {

// (1/N) sum_t a(t+k) b(t), k may be negative.
double cross_cov(const std::vector<double>& a, const std::vector<double>& b, int k) {
  const std::size_t n = a.size();
  double s = 0.0;
  if (k >= 0) {
    const auto kk = static_cast<std::size_t>(k);
    for (std::size_t t = 0; t + kk < n; ++t) s += a[t + kk] * b[t];
  } else {
    const auto kk = static_cast<std::size_t>(-k);
    for (std::size_t t = kk; t < n; ++t) s += a[t - kk] * b[t];
  }
  return s / static_cast<double>(n);
}

void check(const std::vector<double>& x, const char* what) {
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!std::isfinite(x[k])) throw std::invalid_argument(std::string("resid: ") + what + " sample " + std::to_string(k) + " is not finite");
}

}  // namespace

ResidResult resid(const std::vector<double>& e, const std::vector<std::vector<double>>& u, const ResidOptions& opt) {
  const int m = opt.max_lag;
  if (m < 1) throw std::invalid_argument("resid: max_lag must be >= 1");
  if (!(opt.z > 0.0)) throw std::invalid_argument("resid: the band width must be positive");
  if (e.size() < static_cast<std::size_t>(m) + 2)
    throw std::invalid_argument("resid: " + std::to_string(e.size()) + " residuals are too few for " + std::to_string(m) + " lags");
  check(e, "residual");
  ResidResult r;
  const std::size_t n = e.size();
  r.samples = n;
  for (int k = -m; k <= m; ++k) r.lags.push_back(k);
  std::vector<double> re(static_cast<std::size_t>(m) + 1);
  for (int k = 0; k <= m; ++k) re[static_cast<std::size_t>(k)] = cross_cov(e, e, k);
  if (!(re[0] > 0.0)) throw std::invalid_argument("resid: the residuals are all zero (a perfect fit has nothing to test)");
  const double sqrt_n = std::sqrt(static_cast<double>(n));
  r.acf_bound = opt.z / sqrt_n;
  for (int k = -m; k <= m; ++k) {
    const double v = re[static_cast<std::size_t>(std::abs(k))] / re[0];
    r.acf.push_back(v);
    if (k > 0) {
      r.max_abs_acf = std::max(r.max_abs_acf, std::abs(v));
      if (std::abs(v) > r.acf_bound) ++r.acf_violations;
    }
  }
  r.acf_pass = r.acf_violations == 0;

  for (const std::vector<double>& ui : u) {
    if (ui.size() != n) throw std::invalid_argument("resid: input and residuals differ in length");
    check(ui, "input");
    std::vector<double> ru(static_cast<std::size_t>(m) + 1);
    for (int k = 0; k <= m; ++k) ru[static_cast<std::size_t>(k)] = cross_cov(ui, ui, k);
    if (!(ru[0] > 0.0)) throw std::invalid_argument("resid: an input is all zero");
    double p = re[0] * ru[0], pw = p;
    for (int k = 1; k <= m; ++k) {
      const double term = re[static_cast<std::size_t>(k)] * ru[static_cast<std::size_t>(k)];
      p += 2.0 * term;
      pw += 2.0 * (1.0 - static_cast<double>(k) / (m + 1.0)) * term;
    }
    if (!(p > 0.0)) p = pw > 0.0 ? pw : re[0] * ru[0];
    const double norm = std::sqrt(re[0] * ru[0]);
    const double bound = opt.z * std::sqrt(p) / sqrt_n / norm;
    std::vector<double> c;
    int out = 0, out_pos = 0;
    for (int k = -m; k <= m; ++k) {
      const double v = cross_cov(e, ui, k) / norm;
      c.push_back(v);
      if (std::abs(v) > bound) {
        ++out;
        if (k >= 0) ++out_pos;
      }
    }
    r.ccf.push_back(c);
    r.ccf_bound.push_back(bound);
    r.ccf_violations.push_back(out);
    r.ccf_violations_positive.push_back(out_pos);
    r.ccf_pass = r.ccf_pass && out == 0;
  }
  return r;
}

ResidResult resid(const PolyModel& m, const IdData& data, const ResidOptions& opt) {
  return resid(prediction_errors(m, data), data.u, opt);
}

ResidResult resid(const IdTf& m, const IdData& data, const ResidOptions& opt) {
  return resid(to_discrete(m, data.ts), data, opt);
}

}  // namespace microrov::sysid
