#include "microrov/sysid/poly_model.hpp"

#include <cmath>
#include <stdexcept>

namespace microrov::sysid {

const char* to_string(Structure s) {
  switch (s) {
    case Structure::arx: return "arx";
    case Structure::armax: return "armax";
    case Structure::oe: return "oe";
  }
  return "?";
}

PolyModel PolyModel::with_orders(Structure s, int na, const std::vector<int>& nb, int nc, const std::vector<int>& nf,
                                 const std::vector<int>& nk, double ts) {
  if (na < 0 || nc < 0) throw std::invalid_argument("orders must be >= 0");
  if (nb.size() != nk.size() || (!nf.empty() && nf.size() != nb.size()))
    throw std::invalid_argument("one nb, nk (and nf) per input is required");
  PolyModel m;
  m.structure = s;
  m.ts = ts;
  m.a.assign(static_cast<std::size_t>(na) + 1, 0.0);
  m.a[0] = 1.0;
  m.c.assign(static_cast<std::size_t>(nc) + 1, 0.0);
  m.c[0] = 1.0;
  m.nk = nk;
  for (std::size_t i = 0; i < nb.size(); ++i) {
    if (nb[i] < 0 || nk[i] < 0) throw std::invalid_argument("nb and nk must be >= 0");
    m.b.emplace_back(static_cast<std::size_t>(nk[i] + nb[i]), 0.0);
    const int nfi = nf.empty() ? 0 : nf[i];
    if (nfi < 0) throw std::invalid_argument("nf must be >= 0");
    m.f.emplace_back(static_cast<std::size_t>(nfi) + 1, 0.0);
    m.f.back()[0] = 1.0;
    m.input_names.push_back(nb.size() == 1 ? "u" : std::string("u").append(std::to_string(i + 1)));
  }
  return m;
}

std::size_t PolyModel::parameter_count() const {
  std::size_t d = static_cast<std::size_t>(na() + nc());
  for (std::size_t i = 0; i < inputs(); ++i) d += static_cast<std::size_t>(nb(i) + nf(i));
  return d;
}

Eigen::VectorXd PolyModel::parameters() const {
  Eigen::VectorXd th(static_cast<Eigen::Index>(parameter_count()));
  Eigen::Index j = 0;
  for (std::size_t k = 1; k < a.size(); ++k) th(j++) = a[k];
  for (std::size_t i = 0; i < inputs(); ++i)
    for (std::size_t k = static_cast<std::size_t>(nk[i]); k < b[i].size(); ++k) th(j++) = b[i][k];
  for (std::size_t k = 1; k < c.size(); ++k) th(j++) = c[k];
  for (std::size_t i = 0; i < inputs(); ++i)
    for (std::size_t k = 1; k < f[i].size(); ++k) th(j++) = f[i][k];
  return th;
}

void PolyModel::set_parameters(const Eigen::VectorXd& th) {
  if (static_cast<std::size_t>(th.size()) != parameter_count()) throw std::invalid_argument("set_parameters: wrong length");
  Eigen::Index j = 0;
  for (std::size_t k = 1; k < a.size(); ++k) a[k] = th(j++);
  for (std::size_t i = 0; i < inputs(); ++i)
    for (std::size_t k = static_cast<std::size_t>(nk[i]); k < b[i].size(); ++k) b[i][k] = th(j++);
  for (std::size_t k = 1; k < c.size(); ++k) c[k] = th(j++);
  for (std::size_t i = 0; i < inputs(); ++i)
    for (std::size_t k = 1; k < f[i].size(); ++k) f[i][k] = th(j++);
}

std::vector<std::string> PolyModel::parameter_names() const {
  std::vector<std::string> n;
  // std::string::append throughout: GCC 12 warns falsely (-Wrestrict) on "x" + std::string.
  auto name = [&](char letter, int k, std::size_t input, bool per_input) {
    std::string s(1, letter);
    s.append(std::to_string(k));
    if (per_input && inputs() > 1) s.append("(").append(input_names[input]).append(")");
    return s;
  };
  for (int k = 1; k <= na(); ++k) n.push_back(name('a', k, 0, false));
  for (std::size_t i = 0; i < inputs(); ++i)
    for (int k = 1; k <= nb(i); ++k) n.push_back(name('b', k, i, true));
  for (int k = 1; k <= nc(); ++k) n.push_back(name('c', k, 0, false));
  for (std::size_t i = 0; i < inputs(); ++i)
    for (int k = 1; k <= nf(i); ++k) n.push_back(name('f', k, i, true));
  return n;
}

Eigen::VectorXd PolyModel::standard_deviations() const {
  const auto d = static_cast<Eigen::Index>(parameter_count());
  if (covariance.rows() != d || covariance.cols() != d) return Eigen::VectorXd::Zero(d);
  return covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
}

Poly PolyModel::a_std() const {
  const Eigen::VectorXd s = standard_deviations();
  Poly p(a.size(), 0.0);
  for (std::size_t k = 1; k < a.size(); ++k) p[k] = s(static_cast<Eigen::Index>(k - 1));
  return p;
}

std::vector<Poly> PolyModel::b_std() const {
  const Eigen::VectorXd s = standard_deviations();
  std::vector<Poly> out;
  auto j = static_cast<Eigen::Index>(na());
  for (std::size_t i = 0; i < inputs(); ++i) {
    Poly p(b[i].size(), 0.0);
    for (std::size_t k = static_cast<std::size_t>(nk[i]); k < b[i].size(); ++k) p[k] = s(j++);
    out.push_back(p);
  }
  return out;
}

Poly PolyModel::c_std() const {
  const Eigen::VectorXd s = standard_deviations();
  auto j = static_cast<Eigen::Index>(na());
  for (std::size_t i = 0; i < inputs(); ++i) j += nb(i);
  Poly p(c.size(), 0.0);
  for (std::size_t k = 1; k < c.size(); ++k) p[k] = s(j++);
  return p;
}

std::vector<Poly> PolyModel::f_std() const {
  const Eigen::VectorXd s = standard_deviations();
  auto j = static_cast<Eigen::Index>(na() + nc());
  for (std::size_t i = 0; i < inputs(); ++i) j += nb(i);
  std::vector<Poly> out;
  for (std::size_t i = 0; i < inputs(); ++i) {
    Poly p(f[i].size(), 0.0);
    for (std::size_t k = 1; k < f[i].size(); ++k) p[k] = s(j++);
    out.push_back(p);
  }
  return out;
}

lti::TransferFunction PolyModel::input_tf(std::size_t i) const {
  if (i >= inputs()) throw std::invalid_argument("input_tf: no input " + std::to_string(i));
  return lti::TransferFunction::from_z_inverse(b[i], conv(a, f[i]), ts);
}

lti::TransferFunction PolyModel::noise_tf() const { return lti::TransferFunction::from_z_inverse(c, a, ts); }

std::string PolyModel::label() const {
  std::string s = std::string(to_string(structure)) + " [";
  auto add = [&](int v) {
    if (s.back() != '[') s.push_back(' ');
    s.append(std::to_string(v));
  };
  if (structure == Structure::oe) {
    for (std::size_t i = 0; i < inputs(); ++i) add(nb(i));
    for (std::size_t i = 0; i < inputs(); ++i) add(nf(i));
  } else {
    add(na());
    for (std::size_t i = 0; i < inputs(); ++i) add(nb(i));
    if (structure == Structure::armax) add(nc());
  }
  for (int k : nk) add(k);
  return s + "]";
}

}  // namespace microrov::sysid
