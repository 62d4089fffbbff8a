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

  // G at a point s of the continuous domain (the caller maps discrete models).
  Eigen::MatrixXcd at(Complex s) const;
  // G(jw), or the feed-through D when w is infinite.
  Eigen::MatrixXcd at_frequency(double w) const;

 private:
  Eigen::MatrixXd h_;
  Eigen::MatrixXcd qb_, cq_, d_;
};

}  // namespace microrov::lti::detail
