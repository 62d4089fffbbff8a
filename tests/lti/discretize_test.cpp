#include "microrov/lti/discretize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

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

TEST(D2c, RefusesPolesAtTheOriginWithoutADelayToHoldThem) {
  const TransferFunction delay({1.0}, {1.0, 0.0}, 0.1);  // z^-1
  EXPECT_THROW(d2c(delay), std::domain_error);
  D2cOptions opt;
  opt.add_states = true;
  EXPECT_THROW(d2c(delay, opt), std::domain_error);
  const DelayedTransferFunction c = d2c_with_delay(delay);
  EXPECT_EQ(c.tf.order(), 0);
  EXPECT_DOUBLE_EQ(c.tf.num()[0], 1.0);
  EXPECT_NEAR(c.delay_s, 0.1, 1e-15);
}

// A discrete model with `delay` poles at z = 0 in front of random dynamics of order na: real
// poles of either sign (negative ones need d2c's added states) or a complex pair, in z^-1 form as
// an identified model stores it (B with the delay's leading zeros).
TransferFunction random_delayed_model(std::mt19937& rng, int na, int delay, double ts) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Poly a{1.0};
  int k = 0;
  while (k < na) {
    if (na - k >= 2 && u(rng) > 0.3) {
      const double r = 0.5 + 0.45 * std::abs(u(rng)), th = 0.05 + 1.5 * std::abs(u(rng));
      a = polymul(a, {1.0, -2.0 * r * std::cos(th), r * r});
      k += 2;
    } else {
      const double p = (u(rng) < -0.7 ? -1.0 : 1.0) * (0.2 + 0.75 * std::abs(u(rng)));
      a = polymul(a, {1.0, -p});
      k += 1;
    }
  }
  Poly b(static_cast<std::size_t>(1 + delay), 0.0);
  for (int i = 0; i < na; ++i) b.push_back(u(rng));
  return TransferFunction::from_z_inverse(b, a, ts);
}

// c2d(d2c(G)) = G: coefficients (the relative mismatch of Na Db - Nb Da) to tol, and the
// frequency response on a grid up to the Nyquist frequency to 1000 tol of its largest value (a
// resonance, or an added state's pole-zero pair next to a pole, amplifies the coefficients'
// round-off there).
void expect_samples_back(const TransferFunction& back, const TransferFunction& g, double tol) {
  EXPECT_LE(coefficient_mismatch(back, g), tol) << back.to_string() << " vs " << g.to_string();
  double err = 0.0, peak = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const Complex z = std::polar(1.0, M_PI * std::pow(10.0, -3.0 * (1.0 - k / 200.0)));
    err = std::max(err, std::abs(back(z) - g(z)));
    peak = std::max(peak, std::abs(g(z)));
  }
  EXPECT_LE(err, 1e3 * tol * peak) << back.to_string() << " vs " << g.to_string();
}

TEST(D2c, PolesAtTheOriginBecomeADelayThatSamplesBack) {
  const double ts = 0.1;
  D2cOptions opt;
  opt.add_states = true;
  int added = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    for (int delay = 0; delay <= 3; ++delay) {
      for (int na = 1; na <= 3; ++na) {
        const TransferFunction g = random_delayed_model(rng, na, delay, ts);
        SCOPED_TRACE(g.to_string());
        const DelayedTransferFunction c = d2c_with_delay(g, opt);
        EXPECT_NEAR(c.delay_s, delay * ts, 1e-15);
        EXPECT_GE(c.tf.order(), na);
        added += c.tf.order() - na;
        for (const Complex& p : poles(c.tf)) EXPECT_LT(p.real(), 0.0);  // no spurious fast poles from z = 0
        expect_samples_back(c2d(c, ts), g, 1e-9);
      }
    }
  }
  EXPECT_GT(added, 0);  // negative real poles were among the cases
}

// The message of the std::domain_error that f throws (a failure when it throws none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::domain_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::domain_error";
  return "";
}

TEST(D2c, ADoublePoleAtTheOriginIsNotSplitIntoFastPoles) {
  // nk = 3 in front of a second-order model: z^2 in the denominator. Its roots computed from the
  // companion matrix are +-1e-8, which passed for poles and gave -184 rad/s continuous poles.
  const TransferFunction g = TransferFunction::from_z_inverse({0.0, 0.0, 0.0, 0.5, -0.3}, {1.0, -1.3, 0.42}, 0.1);
  const DelayedTransferFunction c = d2c_with_delay(g);
  EXPECT_NEAR(c.delay_s, 0.2, 1e-15);
  EXPECT_EQ(c.tf.order(), 2);
  expect_samples_back(c2d(c, 0.1), g, 1e-9);
  const std::string why = refusal([&] { (void)d2c(g); });  // a transfer function cannot hold the delay
  EXPECT_NE(why.find("2 poles at z = 0: a pure delay of 2 samples"), std::string::npos) << why;
}

TEST(D2c, RefusesPolesAtTheOriginThatAreNotADelayWithTheReason) {
  // An FIR model z^-1 + 0.5 z^-2 = (z + 0.5) / z^2, and ARX with nb = na + 2: one of the poles at
  // the origin belongs to a moving average, which no single dead time represents. (Before, the
  // split double pole gave "matrix logarithm failed", or a model missing the discrete one.)
  const TransferFunction fir = TransferFunction::from_z_inverse({0.0, 1.0, 0.5}, {1.0}, 0.1);
  const TransferFunction arx = TransferFunction::from_z_inverse({0.0, 0.4, -0.2, 0.1, 0.05}, {1.0, -1.2, 0.35}, 0.1);
  for (const TransferFunction& g : {fir, arx}) {
    const std::string why = refusal([&] { (void)d2c_with_delay(g); });
    EXPECT_NE(why.find("only 1 can be a delay"), std::string::npos) << why;
    EXPECT_NE(why.find("moving average"), std::string::npos) << why;
  }
}

TEST(D2c, ClusterOfEigenvaluesAtTheOriginIsRefusedByName) {
  // A state-space model whose A is nilpotent (a delay line of four states) after a rotation: its
  // eigenvalues come out at |z| ~ 1e-4, round-off of the fourfold zero.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a(1, 0) = a(2, 1) = a(3, 2) = 1.0;
  const Eigen::MatrixXd q = Eigen::MatrixXd::Random(4, 4).householderQr().householderQ();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(4, 1), c = Eigen::MatrixXd::Zero(1, 4), d = Eigen::MatrixXd::Zero(1, 1);
  b(0, 0) = 1.0;
  c(0, 3) = 1.0;
  const StateSpace s(q * a * q.transpose(), q * b, c * q.transpose(), d, 0.1);
  const std::string why = refusal([&] { (void)d2c(s); });
  EXPECT_NE(why.find("poles at z = 0"), std::string::npos) << why;
}

TEST(C2d, DelayOfWholeSamplesAppendsPolesAtTheOrigin) {
  const TransferFunction g({2.0}, {1.0, 2.0});
  const TransferFunction d = c2d(DelayedTransferFunction{g, 0.3}, 0.1);
  const TransferFunction expected = c2d(g, 0.1);
  ASSERT_EQ(d.den().size(), expected.den().size() + 3);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(d.den()[d.den().size() - 1 - k], 0.0);
  EXPECT_THROW(c2d(DelayedTransferFunction{g, 0.15}, 0.1), std::invalid_argument);
  EXPECT_THROW(c2d(DelayedTransferFunction{g, -0.1}, 0.1), std::invalid_argument);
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
