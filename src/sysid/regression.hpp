// Regressors of the ARX family and the checks every estimator makes on its data. Internal.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "microrov/sysid/id_data.hpp"

namespace microrov::sysid::detail {

// n0 = max(na, nk_i + nb_i - 1): the first samples, which serve as initial conditions.
std::size_t arx_start(int na, const std::vector<int>& nb, const std::vector<int>& nk);

// Rows t = n0 .. N-1 of phi(t) = [-y(t-1) .. -y(t-na), u_i(t-nk_i) .. u_i(t-nk_i-nb_i+1)],
// followed by extra_cols columns left for the caller (uninitialised).
Eigen::MatrixXd arx_regressors(const std::vector<double>& y, const std::vector<std::vector<double>>& u, int na,
                               const std::vector<int>& nb, const std::vector<int>& nk, std::size_t n0,
                               Eigen::Index extra_cols = 0);

// Throws DataError unless the data have the expected number of inputs, the inputs and output vary,
// and there are enough samples: N - n0 >= d + 2. label names the model in messages.
void check_data(const IdData& data, std::size_t inputs, std::size_t n0, std::size_t d, const std::string& label);

// Orders: non-negative, nb >= 1, one nb and nk per input. Throws std::invalid_argument.
void check_orders(int na, const std::vector<int>& nb, int nc, const std::vector<int>& nk, const std::string& what);

// The output as an Eigen vector over rows n0 .. N-1.
Eigen::VectorXd tail(const std::vector<double>& x, std::size_t n0);

// Least squares through the R factor of [Phi | Y] (theta = R11^-1 R12, RSS = R22^2), factorised
// in place (m is overwritten). Returns R11 for the covariance. Throws DataError naming the
// parameter whose regressor is (numerically) a combination of the previous ones.
Eigen::VectorXd qr_least_squares(Eigen::MatrixXd& m, Eigen::MatrixXd& r11, double& rss, const std::vector<std::string>& names,
                                 const std::string& where, const std::string& label);

// Least squares by the column-scaled normal equations, for starting values where speed matters
// more than the last digits. Throws DataError when the regressors are linearly dependent.
Eigen::VectorXd ls_normal(const Eigen::MatrixXd& phi, const Eigen::VectorXd& y, const std::string& where, const std::string& label);

// Square instrumental-variable system (Z' Phi) theta = Z' y, solved with column scaling and a
// rank check; throws DataError when the instruments do not determine theta.
Eigen::VectorXd iv_solve(const Eigen::MatrixXd& z, const Eigen::MatrixXd& phi, const Eigen::VectorXd& y, const std::string& where,
                         const std::string& label);
// The same from M = Z' Phi, rhs = Z' y and the column norms of Z and Phi (for equilibration).
Eigen::VectorXd iv_solve_system(const Eigen::MatrixXd& m, const Eigen::VectorXd& rhs, Eigen::VectorXd z_norms,
                                Eigen::VectorXd phi_norms, const std::string& where, const std::string& label);

// Fit % (NRMSE) of the one-step prediction, eps = y - yhat over the same rows as y.
double prediction_fit(const Eigen::VectorXd& y, const Eigen::VectorXd& eps);

}  // namespace microrov::sysid::detail
