// Identified discrete polynomial model (MATLAB's idpoly), in the structure
//
//   A(q) y(t) = sum_i [B_i(q) / F_i(q)] u_i(t) + C(q) e(t),   e white with variance lambda,
//
// which covers ARX (C = F = 1), ARMAX (F = 1) and output error (A = C = 1). Polynomials are in
// ascending powers of q^-1 as MATLAB stores them: A, C and F start with 1; B_i carries nk_i
// leading zeros (the delay) followed by its nb_i coefficients.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "microrov/lti/transfer_function.hpp"
#include "microrov/sysid/filter.hpp"
#include "microrov/sysid/search.hpp"

namespace microrov::sysid {

enum class Structure { arx, armax, oe };
const char* to_string(Structure s);

struct PolyModel {
  Structure structure = Structure::arx;
  Poly a{1.0};
  std::vector<Poly> b;  // one per input
  Poly c{1.0};
  std::vector<Poly> f;  // one per input
  std::vector<int> nk;  // delay of each input, samples
  double ts = 1.0;
  double noise_variance = 0.0;  // lambda
  Eigen::MatrixXd covariance;   // of parameters(); empty when not estimated
  std::vector<std::string> input_names;
  std::string output_name = "y";
  EstimationReport report;

  // Model with the given orders and all free coefficients zero.
  static PolyModel with_orders(Structure s, int na, const std::vector<int>& nb, int nc, const std::vector<int>& nf,
                               const std::vector<int>& nk, double ts);

  std::size_t inputs() const { return b.size(); }
  int na() const { return static_cast<int>(a.size()) - 1; }
  int nb(std::size_t i) const { return static_cast<int>(b[i].size()) - nk[i]; }
  int nc() const { return static_cast<int>(c.size()) - 1; }
  int nf(std::size_t i) const { return static_cast<int>(f[i].size()) - 1; }

  // Free parameters in MATLAB's order: a1..a_na, then per input the nb coefficients of B, then
  // c1..c_nc, then per input f1..f_nf.
  std::size_t parameter_count() const;
  Eigen::VectorXd parameters() const;
  void set_parameters(const Eigen::VectorXd& theta);
  std::vector<std::string> parameter_names() const;  // "a1", "b1" (multi-input: "b1(u_yaw)"), "c1", "f1"

  // Standard deviations (square roots of the covariance diagonal); zeros when there is none.
  Eigen::VectorXd standard_deviations() const;
  // The same laid out like the polynomials: 0 for fixed coefficients (the leading 1, delay zeros).
  Poly a_std() const;
  std::vector<Poly> b_std() const;
  Poly c_std() const;
  std::vector<Poly> f_std() const;

  // G_i(q) = B_i / (A F_i) and H(q) = C / A as discrete transfer functions.
  lti::TransferFunction input_tf(std::size_t i = 0) const;
  lti::TransferFunction noise_tf() const;

  // Name such as "armax [3 2 2 1]" with MATLAB's order vector.
  std::string label() const;
};

}  // namespace microrov::sysid
