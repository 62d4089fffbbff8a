// G(s) = C (sI - A)^-1 B + D at many points s, in O(n^2) each: A is reduced once to upper
// Hessenberg form H = Q' A Q, and each (sI - H) X = Q' B is solved by elimination between
// neighbouring rows (with pivoting) and back substitution. The peak-gain iterations and the mu
// frequency search evaluate hundreds of points on one model.
#pragma once

#include <Eigen/Dense>

#include "microrov/lti/state_space.hpp"

namespace microrov::lti::detail {

class ResponseEvaluator {
 public:
  explicit ResponseEvaluator(const StateSpace& sys);

  // G at a point s of the continuous domain (the caller maps discrete models). Not thread-safe:
  // the elimination works in buffers of the evaluator.
  const Eigen::MatrixXcd& at(Complex s);
  // G(jw), or the feed-through D when w is infinite.
  const Eigen::MatrixXcd& at_frequency(double w);

 private:
  Eigen::MatrixXd h_;
  Eigen::MatrixXcd qb_, cq_, d_;
  Eigen::MatrixXcd m_, x_, g_;  // work space
};

}  // namespace microrov::lti::detail
