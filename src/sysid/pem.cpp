#include "pem.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace microrov::sysid {

InitialCondition parse_initial_condition(const std::string& name) {
  if (name == "zero" || name == "z") return InitialCondition::zero;
  if (name == "estimate" || name == "e") return InitialCondition::estimate;
  throw std::invalid_argument("unknown initial condition '" + name + "' (use zero or estimate)");
}

const char* to_string(InitialCondition ic) { return ic == InitialCondition::zero ? "zero" : "estimate"; }

}  // namespace microrov::sysid

namespace microrov::sysid::detail {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

double loss_of(const VectorXd& eps) { return eps.squaredNorm() / static_cast<double>(eps.size()); }

// Solves (Gs + mu I) x = gs for the scaled symmetric positive semi-definite Gs; a tiny ridge
// keeps a rank-deficient Gram matrix solvable (the step is then the minimum-norm one, nearly).
VectorXd solve_scaled(const MatrixXd& gs, const VectorXd& rhs, double mu) {
  MatrixXd m = gs;
  m.diagonal().array() += mu + 1e-12;
  Eigen::LLT<MatrixXd> llt(m);
  if (llt.info() == Eigen::Success) return llt.solve(rhs);
  return m.completeOrthogonalDecomposition().solve(rhs);
}

std::string lm_label(double mu) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "lm(%.0e)", mu);
  return buf;
}

}  // namespace

PemResult minimise(PemProblem& problem, VectorXd theta, const SearchOptions& opt) {
  if (opt.max_iterations < 0) throw std::invalid_argument("search: max_iterations must be >= 0");
  if (!(opt.tolerance >= 0.0)) throw std::invalid_argument("search: tolerance must be >= 0");
  PemResult r;
  problem.constrain(theta);
  VectorXd eps;
  if (!problem.errors(theta, eps)) throw std::runtime_error("prediction-error search: the initial model is not admissible");
  const auto n = static_cast<double>(eps.size());
  double v = loss_of(eps);
  r.initial_loss = v;
  MatrixXd psi;
  double mu = 1e-3;  // Levenberg-Marquardt damping, relative to the scaled Gram matrix
  r.termination = "maximum number of iterations reached";
  if (opt.max_iterations == 0) r.termination = "no iterations requested";
  VectorXd cand, eps_c;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    if (!(v > 0.0)) {
      r.termination = "exact fit (zero loss)";
      break;
    }
    problem.gradient(theta, eps, psi);
    MatrixXd g_mat = MatrixXd::Zero(psi.cols(), psi.cols());
    g_mat.selfadjointView<Eigen::Lower>().rankUpdate(psi.transpose());
    g_mat = g_mat.selfadjointView<Eigen::Lower>();
    const VectorXd g = psi.transpose() * eps;
    // Scale to a unit diagonal so that parameters of very different size are treated alike.
    VectorXd scale = g_mat.diagonal().cwiseSqrt();
    for (Eigen::Index j = 0; j < scale.size(); ++j)
      if (!(scale(j) > 0.0) || !std::isfinite(scale(j))) scale(j) = 1.0;
    const MatrixXd gs = scale.asDiagonal().inverse() * g_mat * scale.asDiagonal().inverse();
    const VectorXd gsv = g.cwiseQuotient(scale);
    const VectorXd delta_gn = solve_scaled(gs, gsv, 0.0).cwiseQuotient(scale);
    const double expected_pct = 100.0 * g.dot(delta_gn) / n / v;
    const bool small = expected_pct < opt.tolerance;

    bool accepted = false;
    double v_c = v;
    std::string direction;
    VectorXd step;
    auto try_step = [&](const VectorXd& d) {
      cand = theta + d;
      problem.constrain(cand);
      if (!cand.allFinite() || !problem.errors(cand, eps_c)) return false;
      v_c = loss_of(eps_c);
      return std::isfinite(v_c) && v_c < v;
    };
    if (opt.method != SearchMethod::levenberg_marquardt) {
      double alpha = 1.0;
      for (int k = 0; k <= 10 && !accepted; ++k, alpha /= 2.0) {
        if (try_step(alpha * delta_gn)) {
          accepted = true;
          direction = k == 0 ? "gn" : "gn/2^" + std::to_string(k);
        }
      }
    }
    if (!accepted && opt.method != SearchMethod::gauss_newton) {
      for (int k = 0; k < 14 && !accepted; ++k) {
        const VectorXd d = solve_scaled(gs, gsv, mu).cwiseQuotient(scale);
        if (try_step(d)) {
          accepted = true;
          direction = lm_label(mu);
          mu = std::max(mu / 10.0, 1e-9);
        } else {
          mu *= 10.0;
        }
      }
    }
    if (!accepted) {
      r.termination = small ? "near (local) minimum: expected improvement below tolerance"
                            : "no decrease of the loss along the search direction";
      break;
    }
    IterationRecord rec;
    rec.iteration = it;
    rec.loss = v_c;
    rec.expected_improvement_pct = expected_pct;
    const double tn = theta.norm();
    rec.step_norm = (cand - theta).norm() / (tn > 0.0 ? tn : 1.0);
    rec.direction = direction;
    r.history.push_back(rec);
    theta = cand;
    eps = eps_c;
    v = v_c;
    r.iterations = it;
    if (small) {
      r.termination = "near (local) minimum: expected improvement below tolerance";
      break;
    }
    if (rec.step_norm < 1e-14) {
      r.termination = "step below numerical precision";
      break;
    }
  }
  problem.gradient(theta, eps, psi);
  r.theta = std::move(theta);
  r.eps = std::move(eps);
  r.psi = std::move(psi);
  return r;
}

MatrixXd pem_covariance(const MatrixXd& psi, const VectorXd& eps, double& lambda) {
  const Eigen::Index n = psi.rows(), d = psi.cols();
  lambda = n > d ? eps.squaredNorm() / static_cast<double>(n - d) : std::numeric_limits<double>::quiet_NaN();
  const MatrixXd g = psi.transpose() * psi;
  VectorXd scale = g.diagonal().cwiseSqrt();
  for (Eigen::Index j = 0; j < d; ++j)
    if (!(scale(j) > 0.0)) scale(j) = 1.0;
  const MatrixXd gs = scale.asDiagonal().inverse() * g * scale.asDiagonal().inverse();
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(gs);
  const VectorXd ev = es.eigenvalues();
  VectorXd inv(d);
  for (Eigen::Index j = 0; j < d; ++j)
    inv(j) = ev(j) > 1e-13 * ev.maxCoeff() ? 1.0 / ev(j) : std::numeric_limits<double>::infinity();
  if (!inv.allFinite()) {
    // A direction the data do not determine: infinite variances rather than invented numbers.
    MatrixXd c = MatrixXd::Zero(d, d);
    c.diagonal().setConstant(std::numeric_limits<double>::infinity());
    return c;
  }
  const MatrixXd gs_inv = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
  return lambda * (scale.asDiagonal().inverse() * gs_inv * scale.asDiagonal().inverse());
}

}  // namespace microrov::sysid::detail
