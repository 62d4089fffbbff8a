#include "microrov/lti/interconnect.hpp"

#include <gtest/gtest.h>

#include "microrov/vehicle/paper_models.hpp"
#include "test_helpers.hpp"

namespace microrov::lti {
namespace {

const Complex points[] = {{0.3, 0.1}, {0.0, 0.7}, {1.3, -0.4}, {-0.2, 2.5}};

TEST(Interconnect, SeriesAndParallelEvaluatePointwise) {
  const TransferFunction a({1.0, 2.0}, {1.0, 3.0, 1.0}), b({4.0}, {1.0, 0.5});
  for (const Complex& s : points) {
    EXPECT_NEAR(std::abs(series(a, b)(s) - a(s) * b(s)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(parallel(a, b)(s) - (a(s) + b(s))), 0.0, 1e-12);
    EXPECT_NEAR(std::abs((a - b)(s) - (a(s) - b(s))), 0.0, 1e-12);
  }
}

TEST(Interconnect, FeedbackIdentities) {
  const TransferFunction g = vehicle::paper_yaw(), h({1.0}, {0.1, 1.0});
  for (const Complex& s : points) {
    const Complex gs = g(s), hs = h(s);
    EXPECT_NEAR(std::abs(feedback(g, h)(s) - gs / (1.0 + gs * hs)), 0.0, 1e-12 * std::abs(gs));
    EXPECT_NEAR(std::abs(feedback(g, h, +1)(s) - gs / (1.0 - gs * hs)), 0.0, 1e-12 * std::abs(gs));
    EXPECT_NEAR(std::abs(feedback(g, 1.0)(s) - gs / (1.0 + gs)), 0.0, 1e-12 * std::abs(gs));
  }
  // Unity negative feedback of k/s is the first-order lag k/(s + k).
  const TransferFunction t = feedback(TransferFunction({3.0}, {1.0, 0.0}));
  EXPECT_EQ(t.num(), (Poly{3.0}));
  EXPECT_EQ(t.den(), (Poly{1.0, 3.0}));
  EXPECT_THROW(feedback(g, h, 0), std::invalid_argument);
}

TEST(Interconnect, RefusesMixedSampleTimes) {
  const TransferFunction c({1.0}, {1.0, 1.0}), d({1.0}, {1.0, -0.5}, 0.1);
  EXPECT_THROW(series(c, d), std::invalid_argument);
  EXPECT_THROW(feedback(c, d), std::invalid_argument);
}

}  // namespace
}  // namespace microrov::lti
