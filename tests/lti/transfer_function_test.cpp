#include "microrov/lti/transfer_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "microrov/lti/minreal.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "test_helpers.hpp"

namespace microrov::lti {
namespace {

using testing::expect_roots_near;

TEST(TransferFunction, StoresMonicDenominatorAndDropsNumeratorLeadingZeros) {
  const TransferFunction g({0.0, 2.0, 4.0}, {2.0, 6.0, 4.0});
  EXPECT_EQ(g.num(), (Poly{1.0, 2.0}));
  EXPECT_EQ(g.den(), (Poly{1.0, 3.0, 2.0}));
  EXPECT_EQ(g.order(), 2);
  EXPECT_EQ(g.relative_degree(), 1);
  EXPECT_TRUE(g.is_strictly_proper());
  EXPECT_FALSE(g.is_discrete());
}

TEST(TransferFunction, RejectsBadPolynomials) {
  EXPECT_THROW(TransferFunction(Poly{1.0}, Poly{}), std::invalid_argument);
  EXPECT_THROW(TransferFunction(Poly{}, Poly{1.0}), std::invalid_argument);
  EXPECT_THROW(TransferFunction({1.0}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(TransferFunction({1.0}, {1.0, INFINITY}), std::invalid_argument);
  EXPECT_THROW(TransferFunction({1.0}, {1.0, 1.0}, -0.1), std::invalid_argument);
}

TEST(TransferFunction, ZInverseFormRoundTrips) {
  // MATLAB stores the paper's ARMAX B as {0, b1, b2}: one sample of delay.
  const Poly b{0.0, -3.201e-06, 6.678e-06};
  const Poly a{1.0, -2.241, 1.552, -0.3099};
  const TransferFunction g = TransferFunction::from_z_inverse(b, a, 0.04);
  EXPECT_EQ(g.den(), a);                       // z^3 - 2.241 z^2 + ...
  EXPECT_EQ(g.num(), (Poly{-3.201e-06, 6.678e-06, 0.0}));  // -3.2e-6 z^2 + 6.7e-6 z... / z^3 scale
  const Poly b_back = g.num_z_inverse(), a_back = g.den_z_inverse();
  ASSERT_EQ(b_back.size(), 4u);
  EXPECT_EQ(b_back[0], 0.0);
  EXPECT_DOUBLE_EQ(b_back[1], -3.201e-06);
  EXPECT_DOUBLE_EQ(b_back[2], 6.678e-06);
  EXPECT_EQ(a_back, a);
  EXPECT_THROW(TransferFunction::from_z_inverse(b, a, 0.0), std::invalid_argument);
}

TEST(TransferFunction, DcGainContinuousDiscreteAndIntegrator) {
  EXPECT_NEAR(dcgain(vehicle::paper_heave()), 0.0007853 / 0.1273, 1e-15);
  EXPECT_NEAR(dcgain(TransferFunction({1.0}, {1.0, -0.5}, 0.1)), 2.0, 1e-15);
  EXPECT_EQ(dcgain(TransferFunction({1.0}, {1.0, 0.0})), INFINITY);
  // An uncancelled common factor (s + 0) gives the limit, not NaN.
  EXPECT_NEAR(dcgain(TransferFunction({1.0, 0.0}, {1.0, 2.0, 0.0})), 0.5, 1e-15);
}

TEST(TransferFunction, PolesAndZerosOfPaperModels) {
  expect_roots_near(poles(vehicle::paper_coupled_armax()), {-24.547, -2.0045, -0.5068}, 2.5e-3);  // as printed, 5 digits
  expect_roots_near(zeros(vehicle::paper_heave()), {-0.0007853 / 0.001124}, 1e-12);
  EXPECT_TRUE(zeros(vehicle::paper_coupled_tf()).empty());
  EXPECT_TRUE(is_stable(vehicle::paper_coupled_tf()));
  EXPECT_FALSE(is_stable(TransferFunction({1.0}, {1.0, 0.0})));
}

TEST(TransferFunction, MinrealCancelsCoincidentPoleZeroPairs) {
  // (s + 1)(s + 3) / ((s + 1)(s + 2)(s + 4)) -> (s + 3) / ((s + 2)(s + 4)), gain kept.
  const TransferFunction g(polyscale(polymul({1.0, 1.0}, {1.0, 3.0}), 5.0), polymul(polymul({1.0, 1.0}, {1.0, 2.0}), {1.0, 4.0}));
  const TransferFunction m = minreal(g);
  EXPECT_EQ(m.order(), 2);
  testing::expect_same_response(m, g, 1e-12);
  // Pairs farther apart than the tolerance stay.
  const TransferFunction h({1.0, 1.001}, {1.0, 3.0, 2.0});
  EXPECT_EQ(minreal(h).order(), 2);
  EXPECT_EQ(minreal(h, 1e-2).order(), 1);
}

TEST(TransferFunction, PidInParallelForm) {
  const TransferFunction c = pid(400.0, 104.0);
  EXPECT_EQ(c.num(), (Poly{400.0, 104.0}));
  EXPECT_EQ(c.den(), (Poly{1.0, 0.0}));
  const TransferFunction f = pid(2.0, 3.0, 0.5, 0.1);  // 2 + 3/s + 0.5 s / (0.1 s + 1)
  const Complex s(0.4, 1.7);
  const Complex expected = 2.0 + 3.0 / s + 0.5 * s / (0.1 * s + 1.0);
  EXPECT_NEAR(std::abs(f(s) - expected), 0.0, 1e-12);
  EXPECT_EQ(pid(2.0, 0.0).order(), 0);
}

TEST(TransferFunction, PrintsReadably) {
  EXPECT_EQ(TransferFunction({1.0, 2.0}, {1.0, 0.5, 0.0}).to_string(), "(s + 2) / (s^2 + 0.5 s)");
  EXPECT_EQ(TransferFunction({1.0}, {1.0, -0.5}, 0.1).to_string(), "(1) / (z - 0.5), Ts = 0.1 s");
}

}  // namespace
}  // namespace microrov::lti
