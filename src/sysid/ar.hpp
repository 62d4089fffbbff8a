// Autoregressive fits and the auxiliary-model helpers of the IV estimators. Internal.
#pragma once

#include <string>
#include <vector>

#include "microrov/sysid/filter.hpp"
#include "microrov/sysid/id_data.hpp"
#include <Eigen/Dense>

namespace microrov::sysid::detail {

// L(q) = 1 + l1 q^-1 + ... + l_n q^-n with L(q) x = white, by least squares over t = n .. N-1.
Poly ar_least_squares(const std::vector<double>& x, int order);

// The same from the biased autocorrelation by the Levinson-Durbin recursion (Yule-Walker):
// O(N n) and always stable. Used for the long AR model of the ARMAX start.
Poly ar_yule_walker(const double* x, std::size_t n, int order);

// sum_i (B_i / A) u_i from rest.
std::vector<double> simulate_aux(const Poly& a, const std::vector<Poly>& b, const std::vector<std::vector<double>>& u);

// Basic IV estimate of the ARX parameters with instruments from the auxiliary model (aux_a is
// stabilised first); phi and y are the regressors and output rows from n0.
Eigen::VectorXd iv_arx(const IdData& data, const Eigen::MatrixXd& phi, const Eigen::VectorXd& y, int na, std::size_t n0,
                       const Poly& aux_a, const std::vector<Poly>& aux_b, const std::string& label);

// x <- x / C(q) in place from zero initial state, C monic.
void ar_filter_inplace(const Poly& c, double* x, Eigen::Index n);

}  // namespace microrov::sysid::detail
