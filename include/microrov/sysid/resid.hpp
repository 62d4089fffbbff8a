// Residual analysis as MATLAB's resid: whiteness of the one-step prediction errors and their
// independence from the inputs, with the 99 % confidence band.
#pragma once

#include <vector>

#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/id_tf.hpp"
#include "microrov/sysid/poly_model.hpp"

namespace microrov::sysid {

struct ResidOptions {
  int max_lag = 25;          // M: lags -M .. M (MATLAB's MaxLag)
  double z = 2.58;           // band half-width in standard deviations: 99 % (MATLAB's 2.58)
};

// With R_x(k) = (1/N) sum_t x(t+k) x(t) and R_eu(k) = (1/N) sum_t e(t+k) u(t) (biased, no mean
// removal, as MATLAB's covf):
//   acf(k) = R_e(k) / R_e(0),                    band  z / sqrt(N)
//   ccf(k) = R_eu(k) / sqrt(R_e(0) R_u(0)),      band  z sqrt(P / N) / sqrt(R_e(0) R_u(0)),
//   P = sum_{k=-M..M} R_e(k) R_u(k)
// (Ljung's variance of sqrt(N) R_eu for white e independent of a possibly coloured u; when P is
// not positive, the Bartlett-weighted sum is used, which is). A test passes when every lag is
// inside the band: the acf over 1 <= |k| <= M, the ccf over -M <= k <= M.
struct ResidResult {
  std::vector<int> lags;  // -M .. M
  std::vector<double> acf;
  double acf_bound = 0.0;
  bool acf_pass = true;
  int acf_violations = 0;  // lags 1 .. M outside the band
  std::vector<std::vector<double>> ccf;  // per input
  std::vector<double> ccf_bound;         // per input
  bool ccf_pass = true;                  // all inputs, all lags
  std::vector<int> ccf_violations;          // per input, lags -M .. M outside the band
  std::vector<int> ccf_violations_positive;  // of which at lags >= 0 (unmodelled dynamics)
  std::size_t samples = 0;
  double max_abs_acf = 0.0;  // over 1 <= |k| <= M
};

// On given residuals e and inputs u (each the length of e). Throws std::invalid_argument for
// fewer than max_lag + 2 samples, an all-zero e or input, or non-finite values.
ResidResult resid(const std::vector<double>& e, const std::vector<std::vector<double>>& u, const ResidOptions& opt = {});

// On the model's one-step prediction errors over the data (initial conditions estimated).
ResidResult resid(const PolyModel& m, const IdData& data, const ResidOptions& opt = {});
ResidResult resid(const IdTf& m, const IdData& data, const ResidOptions& opt = {});

}  // namespace microrov::sysid
