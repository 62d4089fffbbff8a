// Options and report of the iterative prediction-error minimisation shared by armax, oe and
// tfest (MATLAB's SearchOptions and Report.Termination).
#pragma once

#include <string>
#include <vector>

#include "microrov/sysid/criteria.hpp"

namespace microrov::sysid {

// How the signals before the first sample are treated. zero: as zero (for the polynomial
// predictors, the first n0 samples serve as initial conditions). estimate: the predictor's initial
// state is estimated from the data with the model (MATLAB's 'estimate'); where an estimator does
// this, the estimated initial conditions count in the parameters d of FPE and AIC.
enum class InitialCondition { zero, estimate };
InitialCondition parse_initial_condition(const std::string& name);  // "zero"/"z", "estimate"/"e"
const char* to_string(InitialCondition ic);

// automatic: each iteration tries the Gauss-Newton direction (bisected up to 10 times), then
// Levenberg-Marquardt with growing damping, as MATLAB's 'auto'.
enum class SearchMethod { automatic, gauss_newton, levenberg_marquardt };

struct SearchOptions {
  int max_iterations = 20;  // MATLAB's default
  // Percent: stop once the improvement of the loss that the Gauss-Newton step predicts is below
  // this fraction of the loss (MATLAB's Tolerance, 0.01). That last step is still taken.
  double tolerance = 0.01;
  SearchMethod method = SearchMethod::automatic;
};

// Options of the prediction-error estimators (armax, oe).
struct PemOptions {
  InitialCondition initial_condition = InitialCondition::estimate;
  SearchOptions search;
};

// What one iteration did.
struct IterationRecord {
  int iteration = 0;
  double loss = 0.0;                      // after the step
  double expected_improvement_pct = 0.0;  // of the Gauss-Newton step, before taking it
  double step_norm = 0.0;                 // |delta theta| / |theta|
  std::string direction;                  // "gn", "gn/2^k" (bisected), "lm(mu)"
};

// How an estimate was made and how good it is on the estimation data.
struct EstimationReport {
  std::string method;             // e.g. "armax: LS-IV start, then prediction-error minimisation"
  std::string initial_condition;  // "zero", "estimate" or "truncate" (the first samples are conditions)
  std::string termination;        // why the iterations stopped ("" for non-iterative methods)
  int iterations = 0;
  double initial_loss = 0.0;      // loss of the non-iterative start
  std::vector<IterationRecord> history;
  std::size_t samples = 0;        // N: residuals in the criterion
  std::size_t parameters = 0;     // d: estimated parameters, including estimated initial conditions
  Criteria criteria;              // loss, FPE, AIC ... on the estimation data
  double fit_pct = 0.0;           // one-step prediction fit on the estimation data (MATLAB's Report.Fit.FitPercent)
};

}  // namespace microrov::sysid
