#include "microrov/lti/loop_analysis.hpp"

#include "microrov/lti/error_integrals.hpp"
#include "microrov/lti/interconnect.hpp"
#include "microrov/lti/time_response.hpp"

namespace microrov::lti {

LoopAnalysis analyze_loop(const TransferFunction& plant, const TransferFunction& controller, const StepInfoOptions& opt) {
  const TransferFunction l = series(controller, plant);
  TransferFunction t = feedback(l, 1.0);
  Roots p = poles(t);
  bool stable = true;
  for (const Complex& x : p)
    if (t.is_discrete() ? std::abs(x) >= 1.0 : x.real() >= 0.0) stable = false;
  Margins m = margin(l);
  StepInfo s = step_info(t, opt);
  return {l, std::move(t), std::move(p), stable, std::move(m), s};
}

double step_itae(const TransferFunction& closed_loop, double horizon, double dt) {
  const TimeResponse r = step(closed_loop, {horizon, dt});
  std::vector<double> e(r.y.size());
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = 1.0 - r.y[k];
  return itae(r.t, e);
}

}  // namespace microrov::lti
