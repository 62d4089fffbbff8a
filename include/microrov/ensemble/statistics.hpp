// The statistics an ensemble is summarised by: binomial pass rates with Wilson score intervals,
// percentiles by MATLAB's prctile convention, and Spearman's rank correlation.
#pragma once

#include <cstddef>
#include <vector>

namespace microrov::ensemble {

struct Interval {
  double lo = 0.0, hi = 0.0;
};

// The two-sided Wilson score interval of a proportion, k successes in n trials, at the normal
// quantile z (1.959964 for 95 %): never outside [0, 1], and not empty at k = 0 or k = n.
Interval wilson(std::size_t k, std::size_t n, double z = 1.959963984540054);

// The p-th percentile (0 <= p <= 100) as MATLAB's prctile: the sorted values sit at
// 100 (i - 0.5) / n, linear interpolation between them, the extremes outside. +inf values are
// allowed (a diverged or never-settled sample) and give +inf where they are reached; NaN is refused.
double percentile(std::vector<double> values, double p);

// Ranks 1..n with ties given their average rank.
std::vector<double> ranks(const std::vector<double>& values);

// Spearman's rho: Pearson's correlation of the ranks (ties averaged); 0 when either variable
// does not vary (no evidence of an association either way).
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace microrov::ensemble
