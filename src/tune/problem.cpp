#include "microrov/tune/problem.hpp"

#include <cmath>
#include <stdexcept>

#include "microrov/tune/cost.hpp"

namespace microrov::tune {

pagmo::vector_double PiTuningProblem::fitness(const pagmo::vector_double& x) const {
  if (!cost) throw std::logic_error("PiTuningProblem: no cost function");
  double c = cost(x[0], x[1]);
  if (!std::isfinite(c)) c = divergence_cost(0.0, 1.0);  // never hand NaN or Inf to an optimiser
  if (convergence) convergence->record(c);
  return {c};
}

}  // namespace microrov::tune
