// The vehicle's 2 x 2 heave-yaw loop: its realisation matches the three models, and because the
// plant and controller are lower triangular its closed loop and its stability margins are those of
// the two SISO loops, with or without the feed-forward.
#include "microrov/vehicle/coupled_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "microrov/lti/disk_margin.hpp"
#include "microrov/lti/hinf_norm.hpp"
#include "microrov/lti/interconnect.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/lti/robustness.hpp"

namespace microrov::vehicle {
namespace {

TEST(CoupledLoop, PlantRealisesTheThreeModels) {
  const CoupledModels m = paper_coupled_models();
  const lti::StateSpace p = coupled_plant(m);
  ASSERT_EQ(p.inputs(), 2);
  ASSERT_EQ(p.outputs(), 2);
  for (double w : {0.0, 0.1, 1.0, 7.0}) {
    const Eigen::MatrixXcd g = lti::freqresp(p, w);
    const lti::Complex s(0.0, w);
    EXPECT_NEAR(std::abs(g(0, 0) - m.heave(s)), 0.0, 1e-12 * std::abs(m.heave(s)));
    EXPECT_EQ(std::abs(g(0, 1)), 0.0);
    EXPECT_NEAR(std::abs(g(1, 0) - m.coupled(s)), 0.0, 1e-12 * std::abs(m.coupled(s)));
    EXPECT_NEAR(std::abs(g(1, 1) - m.yaw(s)), 0.0, 1e-12 * std::abs(m.yaw(s)));
  }
}

TEST(CoupledLoop, ControllerCarriesTheFeedForwardOnTheHeaveCommand) {
  const lti::StateSpace k = decentralised_pi(paper_heave_mpa, paper_yaw_mpa, -0.4);
  const lti::Complex s(0.0, 0.8);
  const Eigen::MatrixXcd g = lti::freqresp(k, 0.8);
  const lti::Complex ch = paper_heave_mpa.kp + paper_heave_mpa.ki / s, cy = paper_yaw_mpa.kp + paper_yaw_mpa.ki / s;
  EXPECT_NEAR(std::abs(g(0, 0) - ch), 0.0, 1e-9);
  EXPECT_EQ(std::abs(g(0, 1)), 0.0);
  EXPECT_NEAR(std::abs(g(1, 0) + 0.4 * ch), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(g(1, 1) - cy), 0.0, 1e-9);
}

TEST(CoupledLoop, MultiloopMarginIsTheWorseAxisWithOrWithoutFeedForward) {
  const CoupledModels m = paper_coupled_models();
  const lti::DiskMargin heave = lti::diskmargin(lti::pid(paper_heave_mpa.kp, paper_heave_mpa.ki) * m.heave);
  const lti::DiskMargin yaw = lti::diskmargin(lti::pid(paper_yaw_mpa.kp, paper_yaw_mpa.ki) * m.yaw);
  for (double ff : {0.0, -0.3}) {
    const lti::LoopRobustness r = lti::robustness(coupled_plant(m), decentralised_pi(paper_heave_mpa, paper_yaw_mpa, ff));
    ASSERT_TRUE(r.stable) << "ff " << ff;
    EXPECT_NEAR(r.input_loop_at_a_time[0].alpha, heave.alpha, 1e-8);
    EXPECT_NEAR(r.input_loop_at_a_time[1].alpha, yaw.alpha, 1e-8);
    EXPECT_NEAR(r.output_loop_at_a_time[0].alpha, heave.alpha, 1e-8);
    EXPECT_NEAR(r.output_loop_at_a_time[1].alpha, yaw.alpha, 1e-8);
    EXPECT_NEAR(r.input_multiloop.margin.alpha, std::min(heave.alpha, yaw.alpha), 1e-6);
    EXPECT_NEAR(r.output_multiloop.margin.alpha, std::min(heave.alpha, yaw.alpha), 1e-6);
    EXPECT_TRUE(r.output_multiloop.certified);
    // The closed loop: 2 + 1 heave, 2 + 1 yaw and the coupling model's 3 open-loop poles.
    EXPECT_EQ(r.poles.size(), 9);
  }
}

}  // namespace
}  // namespace microrov::vehicle
