// Identified continuous-time transfer function (MATLAB's idtf) with its parameter covariance.
// The data it came from were sampled with a zero-order-hold input; that is how it is simulated.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "microrov/lti/transfer_function.hpp"
#include "microrov/sysid/poly_model.hpp"
#include "microrov/sysid/search.hpp"

namespace microrov::sysid {

struct IdTf {
  Poly num{0.0};       // descending powers of s: nz + 1 coefficients
  Poly den{1.0};       // monic, np + 1 coefficients
  double data_ts = 0;  // sample time of the estimation data, seconds
  Eigen::MatrixXd covariance;  // of parameters(); empty when not estimated
  double noise_variance = 0.0;
  std::string input_name = "u", output_name = "y";
  EstimationReport report;

  int np() const { return static_cast<int>(den.size()) - 1; }
  int nz() const { return static_cast<int>(num.size()) - 1; }
  lti::TransferFunction tf() const { return lti::TransferFunction(num, den, 0.0); }

  // [num (nz + 1), den without its leading 1 (np)], MATLAB's idtf parameter order.
  Eigen::VectorXd parameters() const;
  Eigen::VectorXd standard_deviations() const;  // zeros when there is no covariance
  Poly num_std() const;
  Poly den_std() const;  // 0 for the leading 1
};

// The exact zero-order-hold discretisation as an output-error PolyModel (A = C = 1, B/F).
PolyModel to_discrete(const IdTf& m, double ts);

}  // namespace microrov::sysid
