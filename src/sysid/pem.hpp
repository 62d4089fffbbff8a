// Iterative prediction-error minimisation (Gauss-Newton / Levenberg-Marquardt) shared by
// armax, oe and tfest. Internal to the library.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "microrov/sysid/search.hpp"

namespace microrov::sysid::detail {

// The criterion V(theta) = |eps(theta)|^2 / N of a model family.
class PemProblem {
 public:
  virtual ~PemProblem() = default;
  // Prediction errors at theta; false when theta is not admissible (an unstable predictor).
  virtual bool errors(const Eigen::VectorXd& theta, Eigen::VectorXd& eps) = 0;
  // psi = d yhat / d theta = -d eps / d theta at theta, one row per residual; eps is errors(theta).
  virtual void gradient(const Eigen::VectorXd& theta, const Eigen::VectorXd& eps, Eigen::MatrixXd& psi) = 0;
  // Moves theta into the admissible set where that can be done without changing the criterion's
  // meaning (reflecting the roots of a noise polynomial). Default: nothing.
  virtual void constrain(Eigen::VectorXd& theta) { (void)theta; }
};

struct PemResult {
  Eigen::VectorXd theta;
  Eigen::VectorXd eps;  // at theta
  Eigen::MatrixXd psi;  // at theta
  int iterations = 0;
  std::string termination;
  double initial_loss = 0.0;
  std::vector<IterationRecord> history;
};

// Minimises from theta0 (constrained first). Throws std::runtime_error if theta0 is not admissible.
PemResult minimise(PemProblem& problem, Eigen::VectorXd theta0, const SearchOptions& opt);

// lambda (Psi' Psi)^-1 with lambda = |eps|^2 / (N - d), the asymptotic covariance of a
// prediction-error estimate; lambda is returned too. Singular directions get infinite variance.
Eigen::MatrixXd pem_covariance(const Eigen::MatrixXd& psi, const Eigen::VectorXd& eps, double& lambda);

}  // namespace microrov::sysid::detail
