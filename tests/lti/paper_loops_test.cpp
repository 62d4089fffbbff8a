// Regression values for the paper's PI loops, cross-checked once against Octave 8 with the control
// package 3.x (margin, pole, feedback); see docs/verification.md for the script.
#include <gtest/gtest.h>

#include "microrov/lti/loop_analysis.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "test_helpers.hpp"

namespace microrov::lti {
namespace {

struct PaperLoop {
  const char* name;
  TransferFunction plant;
  double kp, ki;
  double pm_deg, wcp;  // Octave margin()
  Roots cl_poles;      // Octave pole(feedback(C*G, 1))
};

class PaperLoops : public ::testing::TestWithParam<PaperLoop> {};

TEST_P(PaperLoops, MatchOctave) {
  const PaperLoop& p = GetParam();
  const LoopAnalysis a = analyze_loop(p.plant, pid(p.kp, p.ki));
  EXPECT_TRUE(std::isinf(a.margins.gain_margin_db));  // the paper's "infinite gain margin"
  EXPECT_FALSE(a.margins.wcg.has_value());
  EXPECT_NEAR(a.margins.phase_margin_deg, p.pm_deg, 1e-3);
  ASSERT_TRUE(a.margins.wcp.has_value());
  EXPECT_NEAR(*a.margins.wcp, p.wcp, 1e-4);
  testing::expect_roots_near(a.closed_loop_poles, p.cl_poles, 1e-4);
  EXPECT_TRUE(a.closed_loop_stable);
  EXPECT_TRUE(a.step.ok());
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperLoops,
    ::testing::Values(
        PaperLoop{"heave_mpa", vehicle::paper_heave(), 400, 104, 68.486, 0.6744,
                  {{-0.37291, 0.52015}, {-0.37291, -0.52015}, -0.19939}},
        PaperLoop{"heave_mprl", vehicle::paper_heave(), 550, 120, 71.397, 0.8278,
                  {{-0.46747, 0.55529}, {-0.46747, -0.55529}, -0.17886}},
        PaperLoop{"yaw_mpa", vehicle::paper_yaw(), 270, 68, 42.571, 1.4703,
                  {{-0.66556, 1.56964}, {-0.66556, -1.56964}, -0.24985}},
        PaperLoop{"yaw_mprl", vehicle::paper_yaw(), 230, 90, 39.518, 1.3450,
                  {{-0.58316, 1.41174}, {-0.58316, -1.41174}, -0.41199}}),
    [](const ::testing::TestParamInfo<PaperLoop>& loop) { return std::string(loop.param.name); });

TEST(PaperLoops, StepCharacteristicsRegression) {
  // Closed-loop unit-step characteristics of the MPA loops on eqs 29 and 30 (2 % band); Octave
  // agrees when the same definitions are applied to its step() on a 1e-4 s grid.
  const StepInfo h = analyze_loop(vehicle::paper_heave(), pid(400, 104)).step;
  EXPECT_NEAR(h.rise_time, 2.4700, 1e-3);
  EXPECT_NEAR(h.peak_time, 4.6868, 1e-3);
  EXPECT_NEAR(h.overshoot, 3.865, 1e-3);
  EXPECT_NEAR(h.settling_time, 13.2192, 1e-3);
  const StepInfo y = analyze_loop(vehicle::paper_yaw(), pid(270, 68)).step;
  EXPECT_NEAR(y.rise_time, 0.8559, 1e-3);
  EXPECT_NEAR(y.peak_time, 1.9977, 1e-3);
  EXPECT_NEAR(y.overshoot, 25.6299, 1e-3);
  EXPECT_NEAR(y.settling_time, 4.9617, 1e-3);
}

}  // namespace
}  // namespace microrov::lti
