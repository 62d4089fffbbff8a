// Order selection over ranges of orders (MATLAB's arxstruc / selstruc, for any structure).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "microrov/sysid/estimate.hpp"

namespace microrov::sysid {

struct OrderRange {
  int lo = 0;
  int hi = 0;
};

// aic, fpe, bic: the information criterion on the estimation data (smaller is better);
// validation: the simulation fit on the validation data (larger is better; MATLAB's selstruc
// with validation data); residuals: the smallest model (fewest parameters, then lowest AIC)
// whose residuals on the estimation data pass both resid tests at 99 %, the validation a
// control engineer asks of a model before using it (candidates that fail come after, by AIC).
enum class Criterion { aic, fpe, bic, validation, residuals };
Criterion parse_criterion(const std::string& name);
const char* to_string(Criterion c);

struct OrderCandidate {
  std::vector<int> orders;
  Criteria criteria;                      // on the estimation data
  double fit_pct = 0.0;                   // simulation fit on the estimation data
  std::optional<double> validation_fit_pct;
  std::size_t parameters = 0;
  bool resid_pass = false;  // ACF and CCF inside the 99 % band (computed for Criterion::residuals)
  std::string error;  // non-empty: this candidate could not be estimated (why)
};

// Estimates every combination of the ranges (one range per entry of the structure's order
// vector, single-input form) and returns the candidates best first; those that failed come
// last with their reason. Throws std::invalid_argument for bad ranges, more than 500
// combinations, or Criterion::validation without validation data.
std::vector<OrderCandidate> select_order(ModelType type, const IdData& estimation, const IdData* validation,
                                         const std::vector<OrderRange>& ranges, Criterion criterion = Criterion::aic,
                                         const EstimateOptions& opt = {});

}  // namespace microrov::sysid
