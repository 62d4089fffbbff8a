// Integral performance indices of an error signal e(t) sampled at times t (trapezoidal rule):
// IAE = int |e|, ISE = int e^2, ITAE = int t |e|, ITSE = int t e^2.
#pragma once

#include <vector>

namespace microrov::lti {

double iae(const std::vector<double>& t, const std::vector<double>& e);
double ise(const std::vector<double>& t, const std::vector<double>& e);
double itae(const std::vector<double>& t, const std::vector<double>& e);
double itse(const std::vector<double>& t, const std::vector<double>& e);

}  // namespace microrov::lti
