#include "microrov/lti/transfer_matrix.hpp"

#include <stdexcept>
#include <string>

namespace microrov::lti {

StateSpace realize(const std::vector<std::vector<TransferFunction>>& g) {
  if (g.empty() || g.front().empty()) throw std::invalid_argument("transfer matrix: it has no entries");
  const std::size_t rows = g.size(), cols = g.front().size();
  const double ts = g.front().front().ts();
  std::vector<StateSpace> parts;
  std::vector<std::pair<std::size_t, std::size_t>> where;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    if (g[i].size() != cols) throw std::invalid_argument("transfer matrix: row " + std::to_string(i + 1) + " has " + std::to_string(g[i].size()) + " entries, row 1 has " + std::to_string(cols));
    for (std::size_t j = 0; j < cols; ++j) {
      const TransferFunction& e = g[i][j];
      const std::string at = "transfer matrix entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")";
      if (e.ts() != ts) throw std::invalid_argument(at + ": its sample time differs from entry (1, 1)'s");
      if (!e.is_proper()) throw std::invalid_argument(at + ": it is improper (more zeros than poles)");
      StateSpace s = tf2ss(e);
      d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = s.d(0, 0);
      if (s.order() == 0) continue;
      n += s.order();
      parts.push_back(std::move(s));
      where.emplace_back(i, j);
    }
  }
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n), b = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(cols)),
                  c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows), n);
  Eigen::Index k = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const StateSpace& s = parts[p];
    const Eigen::Index m = s.order();
    a.block(k, k, m, m) = s.a;
    b.block(k, static_cast<Eigen::Index>(where[p].second), m, 1) = s.b;
    c.block(static_cast<Eigen::Index>(where[p].first), k, 1, m) = s.c;
    k += m;
  }
  return StateSpace(a, b, c, d, ts);
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  if (first.outputs() != second.inputs())
    throw std::invalid_argument("series: the first model has " + std::to_string(first.outputs()) + " outputs, the second " + std::to_string(second.inputs()) + " inputs");
  if (first.ts != second.ts) throw std::invalid_argument("series: the models have different sample times");
  const Eigen::Index n1 = first.order(), n2 = second.order();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  a.topLeftCorner(n1, n1) = first.a;
  a.bottomLeftCorner(n2, n1) = second.b * first.c;
  a.bottomRightCorner(n2, n2) = second.a;
  Eigen::MatrixXd b(n1 + n2, first.inputs());
  b << first.b, second.b * first.d;
  Eigen::MatrixXd c(second.outputs(), n1 + n2);
  c << second.d * first.c, second.c;
  return StateSpace(a, b, c, second.d * first.d, first.ts);
}

}  // namespace microrov::lti
