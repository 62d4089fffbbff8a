#include "microrov/sysid/id_tf.hpp"

#include "microrov/lti/discretize.hpp"

namespace microrov::sysid {

Eigen::VectorXd IdTf::parameters() const {
  Eigen::VectorXd th(static_cast<Eigen::Index>(num.size() + den.size() - 1));
  Eigen::Index j = 0;
  for (double v : num) th(j++) = v;
  for (std::size_t k = 1; k < den.size(); ++k) th(j++) = den[k];
  return th;
}

Eigen::VectorXd IdTf::standard_deviations() const {
  const auto d = static_cast<Eigen::Index>(num.size() + den.size() - 1);
  if (covariance.rows() != d || covariance.cols() != d) return Eigen::VectorXd::Zero(d);
  return covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
}

Poly IdTf::num_std() const {
  const Eigen::VectorXd s = standard_deviations();
  Poly p(num.size());
  for (std::size_t k = 0; k < num.size(); ++k) p[k] = s(static_cast<Eigen::Index>(k));
  return p;
}

Poly IdTf::den_std() const {
  const Eigen::VectorXd s = standard_deviations();
  Poly p(den.size(), 0.0);
  for (std::size_t k = 1; k < den.size(); ++k) p[k] = s(static_cast<Eigen::Index>(num.size() + k - 1));
  return p;
}

PolyModel to_discrete(const IdTf& m, double ts) {
  const lti::TransferFunction gd = lti::c2d(m.tf(), ts);
  PolyModel p;
  p.structure = Structure::oe;
  p.ts = ts;
  p.a = {1.0};
  p.c = {1.0};
  Poly b = gd.num_z_inverse();
  const Poly f = gd.den_z_inverse();
  int nk = 0;
  while (nk + 1 < static_cast<int>(b.size()) && b[static_cast<std::size_t>(nk)] == 0.0) ++nk;
  // A strictly proper model's zoh equivalent has no direct term; round-off may leave a trace.
  if (nk == 0 && m.num.size() < m.den.size() && b.size() > 1) {
    b[0] = 0.0;
    nk = 1;
  }
  p.b = {b};
  p.f = {f};
  p.nk = {nk};
  p.noise_variance = m.noise_variance;
  p.input_names = {m.input_name};
  p.output_name = m.output_name;
  p.report = m.report;
  return p;
}

}  // namespace microrov::sysid
