#include "microrov/lti/discretize.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "microrov/lti/interconnect.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "test_helpers.hpp"

namespace microrov::lti {
namespace {

using testing::expect_same_response;

TEST(StateSpace, Tf2ssIsControllerCanonicalAndRoundTrips) {
  const TransferFunction g({2.0, 3.0, 4.0}, {1.0, 5.0, 6.0});  // biproper
  const StateSpace s = tf2ss(g);
  EXPECT_EQ(s.order(), 2);
  EXPECT_DOUBLE_EQ(s.a(0, 0), -5.0);
  EXPECT_DOUBLE_EQ(s.a(0, 1), -6.0);
  EXPECT_DOUBLE_EQ(s.a(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(s.d(0, 0), 2.0);
  expect_same_response(ss2tf(s), g, 1e-12);
  EXPECT_THROW(tf2ss(TransferFunction({1.0, 0.0, 0.0}, {1.0, 1.0})), std::invalid_argument);
}

TEST(StateSpace, RejectsInconsistentDimensions) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(2, 2), b(3, 1), c(1, 2), d(1, 1);
  b.setZero();
  c.setZero();
  d.setZero();
  EXPECT_THROW(StateSpace(a, b, c, d), std::invalid_argument);
}

TEST(C2d, ZohOfFirstOrderMatchesClosedForm) {
  // a/(s + a) with zoh: (1 - e^{-aT}) / (z - e^{-aT}).
  const double a = 2.0, ts = 0.1, e = std::exp(-a * ts);
  const TransferFunction d = c2d(TransferFunction({a}, {1.0, a}), ts);
  EXPECT_DOUBLE_EQ(d.ts(), ts);
  ASSERT_EQ(d.den().size(), 2u);
  EXPECT_NEAR(d.den()[1], -e, 1e-14);
  ASSERT_EQ(d.num().size(), 1u);
  EXPECT_NEAR(d.num()[0], 1.0 - e, 1e-14);
}

TEST(C2d, ZohOfDoubleIntegratorMatchesClosedForm) {
  // 1/s^2 with zoh: T^2 (z + 1) / (2 (z - 1)^2).
  const double ts = 0.5;
  const TransferFunction d = c2d(TransferFunction({1.0}, {1.0, 0.0, 0.0}), ts);
  const TransferFunction expected({ts * ts / 2, ts * ts / 2}, {1.0, -2.0, 1.0}, ts);
  expect_same_response(d, expected, 1e-12);
}

TEST(C2d, TustinMatchesBilinearSubstitution) {
  // s -> (2/T)(z - 1)/(z + 1) in 1/(s + 1): T (z + 1) / ((2 + T) z + (T - 2)).
  const double ts = 0.2;
  const TransferFunction d = c2d(TransferFunction({1.0}, {1.0, 1.0}), ts, {Method::tustin});
  const TransferFunction expected({ts, ts}, {2.0 + ts, ts - 2.0}, ts);
  expect_same_response(d, expected, 1e-12);
}

TEST(C2d, TustinPrewarpMatchesFrequencyExactly) {
  const TransferFunction g({1.0}, {1.0, 0.4, 4.0});  // resonance near 2 rad/s
  const double ts = 0.3, w = 2.0;
  const TransferFunction d = c2d(g, ts, {Method::tustin, w});
  const Complex gc = g(Complex(0.0, w)), gd = d(std::polar(1.0, w * ts));
  EXPECT_NEAR(std::abs(gc - gd), 0.0, 1e-10 * std::abs(gc));
}

TEST(C2d, FohOfIntegratorIsTrapezoidal) {
  // 1/s with a triangle hold integrates linear interpolation exactly: T/2 (z + 1)/(z - 1).
  const double ts = 0.25;
  const TransferFunction d = c2d(TransferFunction({1.0}, {1.0, 0.0}), ts, {Method::foh});
  expect_same_response(d, TransferFunction({ts / 2, ts / 2}, {1.0, -1.0}, ts), 1e-12);
}

struct RoundTrip {
  Method method;
  double ts;
};

class C2dD2cRoundTrip : public ::testing::TestWithParam<RoundTrip> {};

TEST_P(C2dD2cRoundTrip, ReturnsThePaperModels) {
  const RoundTrip rt = GetParam();
  for (const auto& m : vehicle::paper_models()) {
    SCOPED_TRACE(m.name);
    const TransferFunction d = c2d(m.tf, rt.ts, {rt.method});
    const TransferFunction back = d2c(d, {rt.method});
    EXPECT_EQ(back.order(), m.tf.order());
    expect_same_response(back, m.tf, 1e-7);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, C2dD2cRoundTrip,
                         ::testing::Values(RoundTrip{Method::zoh, 0.02}, RoundTrip{Method::zoh, 0.1},
                                           RoundTrip{Method::foh, 0.05}, RoundTrip{Method::tustin, 0.05}));

TEST(D2c, RefusesPolesOnTheNegativeRealAxisUnlessAllowedToAddStates) {
  const double ts = 0.1;
  const TransferFunction d({1.0}, {1.0, 0.5}, ts);  // pole at z = -0.5
  EXPECT_THROW(d2c(d), std::domain_error);
  D2cOptions opt;
  opt.add_states = true;
  const TransferFunction c = d2c(d, opt);
  EXPECT_EQ(c.order(), 2);  // a complex pair at log(0.5)/T +/- j pi/T
  for (const Complex& p : poles(c)) {
    EXPECT_NEAR(p.real(), std::log(0.5) / ts, 1e-9);
    EXPECT_NEAR(std::abs(p.imag()), M_PI / ts, 1e-9);
  }
  // Sampling it again with zoh gives back the discrete model (the extra state cancels).
  const TransferFunction again = c2d(c, ts);
  const Complex pts[] = {{0.3, 0.2}, {1.5, 0.0}, {0.0, 0.9}};
  for (const Complex& z : pts) EXPECT_NEAR(std::abs(again(z) - d(z)), 0.0, 1e-9 * std::abs(d(z)));
}

TEST(D2c, RefusesPolesAtTheOrigin) {
  const TransferFunction delay({1.0}, {1.0, 0.0}, 0.1);  // z^-1
  EXPECT_THROW(d2c(delay), std::domain_error);
  D2cOptions opt;
  opt.add_states = true;
  EXPECT_THROW(d2c(delay, opt), std::domain_error);
}

TEST(D2c, TustinRefusesPoleAtMinusOne) {
  EXPECT_THROW(d2c(TransferFunction({1.0}, {1.0, 1.0}, 0.1), {Method::tustin}), std::domain_error);
}

TEST(D2c, ZohOfPaperArmaxGivesAContinuousModel) {
  // The paper's ARMAX(3,2,2,1) A and B polynomials (eqs 25-26). Its sample time is not printed;
  // Ts = 0.04 s places the slowest pole near eq 28's. d2c must produce a third-order model.
  const TransferFunction d = TransferFunction::from_z_inverse({0.0, -3.201e-06, 6.678e-06}, {1.0, -2.241, 1.552, -0.3099}, 0.04);
  const TransferFunction c = d2c(d);
  EXPECT_EQ(c.order(), 3);
  expect_same_response(c2d(c, 0.04), d, 1e-8);
}

TEST(C2d, RejectsBadSampleTimesAndWrongDomains) {
  const TransferFunction g({1.0}, {1.0, 1.0});
  EXPECT_THROW(c2d(g, 0.0), std::invalid_argument);
  EXPECT_THROW(c2d(g, -1.0), std::invalid_argument);
  EXPECT_THROW(d2c(g), std::invalid_argument);
  EXPECT_THROW(c2d(c2d(g, 0.1), 0.1), std::invalid_argument);
  EXPECT_THROW(parse_method("impulse"), std::invalid_argument);
  EXPECT_EQ(parse_method("bilinear"), Method::tustin);
}

}  // namespace
}  // namespace microrov::lti
