#include "microrov/lti/error_integrals.hpp"

#include <cmath>
#include <stdexcept>

namespace microrov::lti {

namespace {
template <class F>
double trapezoid(const std::vector<double>& t, const std::vector<double>& e, F integrand) {
  if (t.size() != e.size()) throw std::invalid_argument("error integral: t and e have different lengths");
  double acc = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    acc += 0.5 * (t[k] - t[k - 1]) * (integrand(t[k - 1], e[k - 1]) + integrand(t[k], e[k]));
  return acc;
}
}  // namespace

double iae(const std::vector<double>& t, const std::vector<double>& e) {
  return trapezoid(t, e, [](double, double x) { return std::abs(x); });
}
double ise(const std::vector<double>& t, const std::vector<double>& e) {
  return trapezoid(t, e, [](double, double x) { return x * x; });
}
double itae(const std::vector<double>& t, const std::vector<double>& e) {
  return trapezoid(t, e, [](double s, double x) { return s * std::abs(x); });
}
double itse(const std::vector<double>& t, const std::vector<double>& e) {
  return trapezoid(t, e, [](double s, double x) { return s * x * x; });
}

}  // namespace microrov::lti
