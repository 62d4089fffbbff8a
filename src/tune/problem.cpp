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

// pagmo's bfe wrapper counts the batch's evaluations on p; the evaluations on the quiet copy are
// not counted twice.
pagmo::vector_double ConvergenceBfe::operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
  const PiTuningProblem* udp = p.extract<PiTuningProblem>();
  if (udp == nullptr || !udp->convergence) return inner_(p, dvs);
  pagmo::problem quiet = p;
  quiet.extract<PiTuningProblem>()->convergence.reset();
  pagmo::vector_double f = inner_(quiet, dvs);
  for (double c : f) udp->convergence->record(c);
  return f;
}

}  // namespace microrov::tune
