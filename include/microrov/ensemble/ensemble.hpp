// A Monte Carlo ensemble of uncertain vehicles flown with one set of gains: every sample's
// outcome (sample_run.hpp), and the summary a builder reads — pass rates with 95 % Wilson
// intervals, percentiles and the worst case of each metric, the parameters that drive failures,
// and the worst samples. Samples are independent: any contiguous range of them can run in another
// thread or process and the outcomes be put together in index order.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "microrov/ensemble/sample_run.hpp"
#include "microrov/ensemble/statistics.hpp"
#include "microrov/vehicle/uncertainty.hpp"

namespace microrov::ensemble {

// Samples [begin, end) of the design, on `threads` threads (0: one per core), in index order.
std::vector<SampleOutcome> run_samples(const vehicle::VehicleParams& nominal, const vehicle::Uncertainty& u,
                                       const vehicle::EnsembleDesign& d, std::size_t begin, std::size_t end,
                                       const Gains& g, const Experiments& e = {}, unsigned threads = 0);

struct PassRate {
  std::string spec;  // "heave.peak_time", ..., "all"
  std::size_t passed = 0, total = 0;
  double rate = 0.0;
  Interval interval;  // 95 % Wilson
};

struct MetricSummary {
  std::string metric;  // "heave.settling_time_s", ...
  double p5 = 0.0, p50 = 0.0, p95 = 0.0, worst = 0.0;  // +inf: not reached (failed samples count)
};

struct Driver {
  std::string parameter;
  double rho_score = 0.0;    // Spearman's rho against the sample's worst spec ratio (score)
  double rho_failure = 0.0;  // ... against failing any spec (1) or none (0)
};

struct Summary {
  std::size_t size = 0;
  std::size_t failed = 0;  // samples that could not be trimmed, diverged or threw
  std::vector<PassRate> pass;       // each spec, then "all"
  std::vector<MetricSummary> metrics;
  std::vector<Driver> drivers;      // by |rho_score|, largest first
  std::vector<std::size_t> worst;   // indices of the failed samples, then the highest scores, worst first
};

// The summary of a whole ensemble's outcomes (index order, as run_samples gives them); `values`
// are each sample's parameter values (VehicleSample::values), for the drivers.
Summary summarise(const std::vector<SampleOutcome>& outcomes, const vehicle::Uncertainty& u,
                  const std::vector<std::vector<double>>& values, std::size_t worst_count = 3);

// The metrics by name, in the order of Summary::metrics, and a sample's value of each.
const std::vector<std::string>& metric_names();
double metric(const SampleOutcome& o, std::size_t i);

}  // namespace microrov::ensemble
