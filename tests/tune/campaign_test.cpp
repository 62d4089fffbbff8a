#include "microrov/tune/campaign.hpp"

#include <gtest/gtest.h>

#include "microrov/tune/evaluator.hpp"
#include "microrov/tune/mprl.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::tune {
namespace {

TEST(Campaign, MpaOnThePaperHeaveLoopIsReproducibleAndReportsTheBound) {
  const LinearEvaluator ev(vehicle::paper_heave(), StepExperiment{});
  CampaignSettings s;
  s.agents = 20;
  s.iterations = 20;
  s.runs = 4;
  s.lo = 20;
  s.hi = 400;
  const CampaignResult a = run_campaign(std::cref(ev), s), b = run_campaign(std::cref(ev), s);
  ASSERT_EQ(a.runs.size(), 4u);
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].seed, s.seed + i);
    EXPECT_EQ(a.runs[i].cost, b.runs[i].cost);
    EXPECT_EQ(a.runs[i].evaluations, 2ull * 20 * 20);
    EXPECT_EQ(a.runs[i].convergence.size(), a.runs[i].evaluations);
    EXPECT_DOUBLE_EQ(a.runs[i].convergence.back(), a.runs[i].cost);
    EXPECT_NEAR(ev(a.runs[i].kp, a.runs[i].ki), a.runs[i].cost, 1e-12);
  }
  EXPECT_LE(a.best.cost, a.mean);
  EXPECT_GE(a.worst, a.mean);
  // As in the paper, the heave optimum of ITAE presses kp against the upper bound 400.
  EXPECT_NEAR(a.best.kp, 400.0, 1.0);
  EXPECT_TRUE(a.best_on_bound);
}

TEST(Campaign, ABoundIsWithinAThousandthOfTheRange) {
  CampaignSettings s;  // [20, 400]: 0.38 from a bound is on it
  EXPECT_EQ(bound_of(400.0, s), Bound::upper);
  EXPECT_EQ(bound_of(399.63, s), Bound::upper);
  EXPECT_EQ(bound_of(399.6, s), Bound::interior);
  EXPECT_EQ(bound_of(20.3, s), Bound::lower);
  EXPECT_EQ(bound_of(20.4, s), Bound::interior);
  EXPECT_EQ(bound_of(210.0, s), Bound::interior);
}

TEST(Campaign, EveryPeerRunsAtTheSameBudget) {
  const LinearEvaluator ev(vehicle::paper_yaw(), StepExperiment{});
  for (const std::string& name : algorithm_names()) {
    SCOPED_TRACE(name);
    CampaignSettings s;
    s.algorithm = name;
    s.agents = 20;
    s.iterations = 15;
    s.runs = 2;
    s.lo = 50;
    s.hi = 300;
    const CampaignResult r = run_campaign(std::cref(ev), s);
    const double budget = 2.0 * 20 * 15;
    for (const RunResult& run : r.runs) {
      EXPECT_LE(run.evaluations, budget + 20) << name;
      EXPECT_GE(run.evaluations, 0.9 * budget) << name;
      EXPECT_GE(run.kp, 50.0);
      EXPECT_LE(run.kp, 300.0);
    }
    EXPECT_LT(r.best.cost, 3.0) << name;  // every method gets near the yaw optimum
  }
  EXPECT_THROW(make_algorithm("nelder", 20, 10, 1), std::invalid_argument);
}

TEST(Mprl, ContourOfAConeIsACircle) {
  std::vector<double> xs, ys, v;
  for (int i = 0; i <= 40; ++i) xs.push_back(-2.0 + 0.1 * i);
  for (int j = 0; j <= 40; ++j) ys.push_back(-2.0 + 0.1 * j);
  for (double x : xs)
    for (double y : ys) v.push_back(std::hypot(x, y));
  const auto lines = contour_lines(xs, ys, v, 1.0);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_GT(lines[0].size(), 40u);
  for (const auto& [x, y] : lines[0]) EXPECT_NEAR(std::hypot(x, y), 1.0, 0.01);
}

TEST(Mprl, ChoosesGainsThatMeetTheYawSpecs) {
  MprlOptions o;
  o.specs = control::yaw_specs;
  o.kp_lo = 50;
  o.kp_hi = 600;
  o.ki_lo = 5;
  o.ki_hi = 300;
  o.kp_steps = o.ki_steps = 25;
  const MprlResult r = mprl(vehicle::paper_yaw(), o);
  ASSERT_EQ(r.grid.size(), 625u);
  ASSERT_TRUE(r.feasible);
  EXPECT_LE(r.choice.peak_time, control::yaw_specs.max_peak_time_s);
  EXPECT_LE(r.choice.overshoot, control::yaw_specs.max_overshoot_pct);
  EXPECT_LE(r.choice.settling_time, control::yaw_specs.max_settling_time_s);
  EXPECT_EQ(r.contours.size(), 3u);
}

// On eq 30 more gain always gives more slack; the choice is the lowest-gain point that meets
// every spec with the required 10 % margin, not the grid's corner.
TEST(Mprl, ChoosesTheLowestGainsThatMeetTheSpecsWithMargin) {
  MprlOptions o;
  o.kp_steps = o.ki_steps = 30;
  const MprlResult r = mprl(vehicle::paper_heave(), o);
  ASSERT_TRUE(r.feasible);
  EXPECT_GE(r.choice.slack, 0.10);
  EXPECT_LT(r.choice.kp, o.kp_hi);
  EXPECT_GT(r.max_slack, r.choice.slack);
  const double chosen = r.choice.kp / o.kp_hi + r.choice.ki / o.ki_hi;
  for (const GridPoint& g : r.grid)
    if (g.kp / o.kp_hi + g.ki / o.ki_hi < chosen - 1e-12) {
      EXPECT_LT(g.slack, 0.10) << g.kp << ", " << g.ki;
    }
}

}  // namespace
}  // namespace microrov::tune
