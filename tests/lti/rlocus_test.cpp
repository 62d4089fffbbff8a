#include "microrov/lti/rlocus.hpp"

#include <gtest/gtest.h>

#include "test_helpers.hpp"

namespace microrov::lti {
namespace {

TEST(Rlocus, ClosedLoopPolesOfASecondOrderLoop) {
  // 1 + k/(s (s + 2)) = 0: s^2 + 2 s + k. k = 1: double pole at -1; k = 5: -1 +/- 2i.
  const TransferFunction g({1.0}, {1.0, 2.0, 0.0});
  testing::expect_roots_near(closed_loop_poles(g, 0.0), {0.0, -2.0}, 1e-12);
  testing::expect_roots_near(closed_loop_poles(g, 1.0), {-1.0, -1.0}, 1e-7);
  testing::expect_roots_near(closed_loop_poles(g, 5.0), {{-1.0, 2.0}, {-1.0, -2.0}}, 1e-12);
}

TEST(Rlocus, BranchesAreContinuous) {
  const TransferFunction g({1.0, 3.0}, {1.0, 4.0, 5.0, 0.0});
  const RootLocus r = rlocus(g);
  ASSERT_GE(r.gains.size(), 100u);
  EXPECT_EQ(r.gains.front(), 0.0);
  testing::expect_roots_near(r.branches.front(), roots(g.den()), 1e-12);
  for (std::size_t i = 1; i < r.branches.size(); ++i) {
    ASSERT_EQ(r.branches[i].size(), 3u);
    for (std::size_t j = 0; j < 3; ++j) {
      // Consecutive gains differ by under 5 %: a branch moves by a small fraction of its size.
      const double step = std::abs(r.branches[i][j] - r.branches[i - 1][j]);
      EXPECT_LT(step, 0.1 * std::max(1.0, std::abs(r.branches[i][j]))) << "branch " << j << " jumps at gain " << r.gains[i];
    }
  }
  EXPECT_THROW(rlocus(g, {-1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace microrov::lti
