// arx: least squares by QR, MATLAB's order and delay conventions, honest standard deviations,
// and agreement with Octave's arx.
#include "microrov/sysid/arx.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "microrov/sysid/filter.hpp"
#include "microrov/sysid/iv4.hpp"
#include "test_data.hpp"

namespace microrov::sysid {
namespace {

using testing::white;

// A y = B u + e with A = 1 - 1.5 q^-1 + 0.7 q^-2, B = q^-1 + 0.5 q^-2 (Ljung's classic example).
const Poly kA{1.0, -1.5, 0.7};
const Poly kB{0.0, 1.0, 0.5};

IdData arx_data(std::size_t n, double noise, std::uint64_t seed) {
  const std::vector<double> u = random_binary(1.0, 1, n, seed);
  std::vector<double> y = filter(kB, kA, u);
  const std::vector<double> w = filter({1.0}, kA, white(n, seed + 7));
  for (std::size_t k = 0; k < n; ++k) y[k] += noise * w[k];
  return IdData(u, y, 1.0);
}

TEST(Arx, RecoversNoiseFreeModelExactly) {
  const PolyModel m = arx(arx_data(200, 0.0, 1), ArxOrders(2, 2, 1));
  ASSERT_EQ(m.a.size(), 3u);
  ASSERT_EQ(m.b[0].size(), 3u);
  EXPECT_EQ(m.b[0][0], 0.0);  // the delay is a stored leading zero, as MATLAB stores it
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(m.a[k], kA[k], 1e-12);
    EXPECT_NEAR(m.b[0][k], kB[k], 1e-12);
  }
  EXPECT_EQ(m.label(), "arx [2 2 1]");
  EXPECT_EQ(m.parameter_names(), (std::vector<std::string>{"a1", "a2", "b1", "b2"}));
  EXPECT_EQ(m.report.samples, 198u);  // n0 = max(na, nb + nk - 1) = 2 samples of initial conditions
}

TEST(Arx, QrSolutionEqualsTheNormalEquations) {
  const IdData d = arx_data(1000, 0.3, 2);
  const PolyModel m = arx(d, ArxOrders(2, 2, 1));
  // Normal equations written out: rows t = 2 .. N-1 of [-y(t-1) -y(t-2) u(t-1) u(t-2)].
  Eigen::MatrixXd phi(998, 4);
  Eigen::VectorXd y(998);
  for (int t = 2; t < 1000; ++t) {
    const auto k = static_cast<std::size_t>(t);
    phi.row(t - 2) << -d.y[k - 1], -d.y[k - 2], d.u[0][k - 1], d.u[0][k - 2];
    y(t - 2) = d.y[k];
  }
  const Eigen::VectorXd theta = (phi.transpose() * phi).ldlt().solve(phi.transpose() * y);
  EXPECT_LT((m.parameters() - theta).norm(), 1e-10 * theta.norm());
  const Eigen::VectorXd e = y - phi * theta;
  const double lambda = e.squaredNorm() / (998.0 - 4.0);
  EXPECT_NEAR(m.noise_variance, lambda, 1e-12 * lambda);
  EXPECT_NEAR(m.report.criteria.loss, e.squaredNorm() / 998.0, 1e-12);
  const Eigen::MatrixXd p = lambda * (phi.transpose() * phi).inverse();
  EXPECT_LT((m.covariance - p).norm(), 1e-9 * p.norm());
}

// The standard deviations mean what they say: over independent experiments the estimates
// scatter by the reported amount.
TEST(Arx, StandardDeviationsMatchTheScatterOverExperiments) {
  const int runs = 300;
  Eigen::MatrixXd est(runs, 4);
  Eigen::VectorXd reported = Eigen::VectorXd::Zero(4);
  for (int r = 0; r < runs; ++r) {
    const PolyModel m = arx(arx_data(400, 0.5, 100 + static_cast<std::uint64_t>(r)), ArxOrders(2, 2, 1));
    est.row(r) = m.parameters().transpose();
    reported += m.standard_deviations() / runs;
  }
  const Eigen::RowVectorXd mean = est.colwise().mean();
  const Eigen::Vector4d truth(kA[1], kA[2], kB[1], kB[2]);
  for (int j = 0; j < 4; ++j) {
    const double sd = std::sqrt((est.col(j).array() - mean(j)).square().sum() / (runs - 1));
    EXPECT_NEAR(sd / reported(j), 1.0, 0.15) << "parameter " << j;
    EXPECT_NEAR(mean(j), truth(j), 4.0 * sd / std::sqrt(runs)) << "bias in parameter " << j;  // unbiased for white e
  }
}

TEST(Arx, DelaysAndSeveralInputsFollowMatlabsConventions) {
  // y = (0.4 q^-3 + 0.2 q^-4) u1 / A + (0.8 + 0.3 q^-1) u2 / A: nk = [3 0], nb = [2 2].
  const std::size_t n = 500;
  const std::vector<double> u1 = random_binary(1.0, 1, n, 5), u2 = random_binary(1.0, 2, n, 6);
  const Poly b1{0.0, 0.0, 0.0, 0.4, 0.2}, b2{0.8, 0.3};
  std::vector<double> y = filter(b1, kA, u1);
  const std::vector<double> y2 = filter(b2, kA, u2);
  for (std::size_t k = 0; k < n; ++k) y[k] += y2[k];
  IdData d({u1, u2}, y, 0.1);
  d.input_names = {"u_heave", "u_yaw"};
  const PolyModel m = arx(d, ArxOrders(2, {2, 2}, {3, 0}));
  ASSERT_EQ(m.b.size(), 2u);
  ASSERT_EQ(m.b[0].size(), b1.size());
  for (std::size_t k = 0; k < b1.size(); ++k) EXPECT_NEAR(m.b[0][k], b1[k], 1e-12);
  for (std::size_t k = 0; k < b2.size(); ++k) EXPECT_NEAR(m.b[1][k], b2[k], 1e-12);
  EXPECT_EQ(m.nk, (std::vector<int>{3, 0}));
  EXPECT_EQ(m.label(), "arx [2 2 2 3 0]");
  EXPECT_EQ(m.parameter_names()[2], "b1(u_heave)");
  EXPECT_EQ(m.report.samples, n - 4);  // n0 = nk + nb - 1 = 4
  EXPECT_THROW(arx(d, ArxOrders(2, 2, 1)), DataError);  // one nb/nk for two inputs
}

TEST(Arx, RegressorsThatAreNotIndependentAreNamed) {
  // A sinusoid is persistently exciting of order 2 only: b3 depends on b1 and b2.
  std::vector<double> u(300), y(300);
  for (std::size_t k = 0; k < u.size(); ++k) {
    u[k] = std::sin(0.3 * static_cast<double>(k));
    y[k] = std::cos(0.3 * static_cast<double>(k)) + 0.01 * std::sin(1.1 * static_cast<double>(k));
  }
  IdData d(u, y, 1.0);
  d.source = "sine.csv";
  try {
    arx(d, ArxOrders(0, 3, 1));
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sine.csv: the data do not determine arx [0 3 1]: the regressor of b3 is a linear combination of the "
              "others (input not persistently exciting, or orders too high)");
  }
  EXPECT_THROW(arx(d, ArxOrders(-1, 2, 1)), std::invalid_argument);
  EXPECT_THROW(arx(d, ArxOrders(2, 0, 1)), std::invalid_argument);
}

// Octave's control package (arx.m, QR on [Phi | Y]) on the same 300 samples; Octave's nk = 0 is
// MATLAB's nk = 1. The data are made with integer arithmetic so that every platform has them.
TEST(Arx, AgreesWithOctave) {
  const std::size_t n = 300;
  const std::vector<double> u = prbs(7, 1.0, 1, n, 3);
  std::vector<double> e(n);
  std::uint32_t x = 12345u;
  for (double& v : e) {
    x = 1664525u * x + 1013904223u;
    v = 0.1 * (static_cast<double>(x) / 4294967296.0 - 0.5);
  }
  std::vector<double> y = filter(kB, kA, u);
  const std::vector<double> w = filter({1.0}, kA, e);
  for (std::size_t k = 0; k < n; ++k) y[k] += w[k];
  const PolyModel m = arx(IdData(u, y, 1.0), ArxOrders(2, 2, 1));
  // octave: sys = arx(iddata(y, u, 1), 'na', 2, 'nb', 2, 'nk', 0); [num, den] = filtdata(sys)
  EXPECT_NEAR(m.a[1], -1.50074411236573, 1e-13);
  EXPECT_NEAR(m.a[2], 0.700797043207124, 1e-13);
  EXPECT_NEAR(m.b[0][1], 0.99907081415544, 1e-13);
  EXPECT_NEAR(m.b[0][2], 0.498630163812923, 1e-13);
}

// Under coloured equation noise least squares is biased and iv4 is not.
TEST(Iv4, IsConsistentWhereArxIsBiased) {
  const Poly c{1.0, -1.4, 0.6};  // low-pass coloured equation error
  double sigma = 0.0;
  const IdData d = testing::armax_data(kA, kB, c, 4000, 10.0, 11, 1.0, 1, &sigma);
  const PolyModel ls = arx(d, ArxOrders(2, 2, 1));
  const PolyModel iv = iv4(d, ArxOrders(2, 2, 1));
  const Eigen::Vector4d truth(kA[1], kA[2], kB[1], kB[2]);
  const Eigen::VectorXd z_ls = (ls.parameters() - truth).cwiseQuotient(ls.standard_deviations());
  const Eigen::VectorXd z_iv = (iv.parameters() - truth).cwiseQuotient(iv.standard_deviations());
  EXPECT_GT(z_ls.cwiseAbs().maxCoeff(), 10.0);  // least squares misses by many standard deviations
  EXPECT_LT(z_iv.cwiseAbs().maxCoeff(), 3.5);   // iv4 within its own (approximate) uncertainty
  EXPECT_LT((iv.parameters() - truth).norm(), 0.1 * (ls.parameters() - truth).norm());
  EXPECT_NE(iv.report.method.find("iv4"), std::string::npos);
}

}  // namespace
}  // namespace microrov::sysid
