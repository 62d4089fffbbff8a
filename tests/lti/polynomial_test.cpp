#include "microrov/lti/polynomial.hpp"

#include <gtest/gtest.h>

#include "test_helpers.hpp"

namespace microrov::lti {
namespace {

using testing::expect_roots_near;

TEST(Polynomial, EvaluatesByHorner) {
  EXPECT_DOUBLE_EQ(polyval({1.0, 3.0, 2.0}, 2.0), 12.0);
  const Complex v = polyval({1.0, 0.0, 1.0}, Complex(0.0, 1.0));
  EXPECT_NEAR(std::abs(v), 0.0, 1e-15);
}

TEST(Polynomial, MultipliesAddsDifferentiates) {
  EXPECT_EQ(polymul({1.0, 1.0}, {1.0, 2.0}), (Poly{1.0, 3.0, 2.0}));
  EXPECT_EQ(polyadd({1.0, 0.0, 0.0}, {2.0, 3.0}), (Poly{1.0, 2.0, 3.0}));
  EXPECT_EQ(polyder({1.0, 3.0, 2.0}), (Poly{2.0, 3.0}));
  EXPECT_EQ(polyder({5.0}), (Poly{0.0}));
}

TEST(Polynomial, TrimsLeadingZerosAndCountsDegree) {
  EXPECT_EQ(trim_leading({0.0, 0.0, 1.0, 2.0}), (Poly{1.0, 2.0}));
  EXPECT_EQ(trim_leading({1e-20, 1.0}, 1e-12), (Poly{1.0}));
  EXPECT_EQ(trim_leading({0.0, 0.0}), (Poly{0.0}));
  EXPECT_EQ(degree({0.0, 3.0, 1.0, 0.0}), 2);
}

TEST(Polynomial, RootsOfKnownPolynomials) {
  expect_roots_near(roots({1.0, 3.0, 2.0}), {-1.0, -2.0}, 1e-12);
  expect_roots_near(roots({1.0, 0.0, 1.0}), {{0.0, 1.0}, {0.0, -1.0}}, 1e-12);
  // Trailing zeros are exact roots at the origin; leading zeros are ignored.
  expect_roots_near(roots({0.0, 1.0, -1.0, 0.0, 0.0}), {1.0, 0.0, 0.0}, 1e-14);
  EXPECT_TRUE(roots({4.0}).empty());
}

TEST(Polynomial, RootsOfPaperEquation17) {
  // The paper: poles of eq 17 at -1.5067 +/- 2.2967i and -0.4616.
  expect_roots_near(roots({1.0, 3.475, 8.936, 3.483}), {{-1.5067, 2.2967}, {-1.5067, -2.2967}, -0.4616}, 5e-5);
}

TEST(Polynomial, RootsOfBadlyScaledPolynomialAreAccurate) {
  // Roots spanning six decades: balancing keeps them to high relative accuracy.
  const Roots r{-1e-3, -1.0, -1e3};
  const Poly p = poly(r);
  const Roots back = testing::sorted(roots(p));
  EXPECT_NEAR(back[0].real(), -1e3, 1e-9);
  EXPECT_NEAR(back[1].real(), -1.0, 1e-12);
  EXPECT_NEAR(back[2].real(), -1e-3, 1e-15);
}

TEST(Polynomial, PolyFromRootsIsTheInverseOfRoots) {
  const Poly p{2.0, -3.0, 5.0, 7.0, -1.0};
  const Poly monic = poly(roots(p));
  ASSERT_EQ(monic.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(monic[i], p[i] / 2.0, 1e-12);
}

TEST(Polynomial, RejectsNonFiniteCoefficients) {
  EXPECT_THROW(roots({1.0, std::nan("")}), std::invalid_argument);
}

TEST(Polynomial, EvenOddSplitRecomposes) {
  const Poly p{3.0, 1.0, 4.0, 1.0, 5.0};  // 3s^4 + s^3 + 4s^2 + s + 5
  Poly e, o;
  even_odd_split(p, e, o);
  EXPECT_EQ(e, (Poly{3.0, 4.0, 5.0}));
  EXPECT_EQ(o, (Poly{1.0, 1.0}));
  const double s = 0.7;
  EXPECT_NEAR(polyval(e, s * s) + s * polyval(o, s * s), polyval(p, s), 1e-14);
}

}  // namespace
}  // namespace microrov::lti
