// Iterative prediction-error minimisation (Gauss-Newton / Levenberg-Marquardt) shared by
// armax, oe and tfest. Internal to the library.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "microrov/sysid/criteria.hpp"
#include "microrov/sysid/search.hpp"
#include "regression.hpp"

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

// Fills what every prediction-error estimate reports from the search's result: the covariance of
// its d model parameters (the nic initial conditions estimated beside them left out), the
// innovation variance, and the estimation report on the data whose measured output is y.
template <typename Model>
void set_pem_results(Model& m, const PemResult& r, const Eigen::VectorXd& y, std::size_t d, std::size_t nic,
                     std::string method, std::string initial_condition) {
  double lambda = 0.0;
  const Eigen::MatrixXd cov = pem_covariance(r.psi, r.eps, lambda);
  m.covariance = cov.topLeftCorner(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(d));
  m.noise_variance = lambda;
  m.report.method = std::move(method);
  m.report.initial_condition = std::move(initial_condition);
  m.report.termination = r.termination;
  m.report.iterations = r.iterations;
  m.report.history = r.history;
  m.report.initial_loss = r.initial_loss;
  m.report.samples = static_cast<std::size_t>(y.size());
  m.report.parameters = d + nic;
  m.report.criteria = criteria(r.eps.squaredNorm() / static_cast<double>(y.size()), m.report.samples, m.report.parameters);
  m.report.fit_pct = prediction_fit(y, r.eps);
}

}  // namespace microrov::sysid::detail
