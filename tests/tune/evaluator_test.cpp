#include "microrov/tune/evaluator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "microrov/lti/interconnect.hpp"
#include "microrov/lti/loop_analysis.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::tune {
namespace {

// Integrator plant, P-only control: e[k+1] = q e[k] with q = 1 - kp dt, so the rectangle-rule
// costs are geometric sums: IAE = dt/(1-q), ISE = dt/(1-q^2), ITAE = dt^2 q/(1-q)^2,
// ITSE = dt^2 q^2/(1-q^2)^2 (the horizon makes the tails negligible).
TEST(LinearEvaluator, CostsMatchGeometricSums) {
  const double kp = 2.0, dt = 0.01, q = 1.0 - kp * dt;
  StepExperiment e;
  e.dt = dt;
  e.horizon_s = 30.0;
  const lti::TransferFunction integrator({1.0}, {1.0, 0.0});
  e.cost = Cost::iae;
  EXPECT_NEAR(LinearEvaluator(integrator, e)(kp, 0.0), dt / (1 - q), 1e-12);
  e.cost = Cost::ise;
  EXPECT_NEAR(LinearEvaluator(integrator, e)(kp, 0.0), dt / (1 - q * q), 1e-12);
  e.cost = Cost::itae;
  EXPECT_NEAR(LinearEvaluator(integrator, e)(kp, 0.0), dt * dt * q / ((1 - q) * (1 - q)), 1e-12);
  e.cost = Cost::itse;
  EXPECT_NEAR(LinearEvaluator(integrator, e)(kp, 0.0), dt * dt * q * q / ((1 - q * q) * (1 - q * q)), 1e-12);
}

TEST(LinearEvaluator, FastLinearPathEqualsThePiLoop) {
  for (const auto& g : {vehicle::paper_heave(), vehicle::paper_yaw(), vehicle::paper_coupled_tf()}) {
    for (Cost c : {Cost::itae, Cost::iae, Cost::ise, Cost::itse}) {
      StepExperiment e;
      e.cost = c;
      e.horizon_s = 30.01;  // not a multiple of four samples
      const LinearEvaluator ev(g, e);
      for (auto [kp, ki] : {std::pair{400.0, 104.0}, std::pair{20.0, 300.0}, std::pair{50.0, 1.0}}) {
        const double fast = ev(kp, ki), slow = ev.saturating(kp, ki);
        EXPECT_NEAR(fast, slow, 1e-9 * std::max(1.0, std::abs(slow))) << kp << " " << ki;
      }
    }
  }
  // Unstable: both report the same divergence cost.
  const LinearEvaluator ev(lti::TransferFunction({1.0}, {1.0, -1.0}), StepExperiment{});
  EXPECT_DOUBLE_EQ(ev(0.5, 0.0), ev.saturating(0.5, 0.0));
}

TEST(LinearEvaluator, DigitalLoopMatchesTheContinuousLoopItae) {
  // At 100 Hz the digital PI is close to the continuous one the paper analyses.
  const lti::TransferFunction g = vehicle::paper_heave();
  StepExperiment e;
  const double digital = LinearEvaluator(g, e)(400.0, 104.0);
  const double continuous = lti::step_itae(lti::feedback(lti::pid(400.0, 104.0) * g, 1.0), 30.0, 1e-3);
  EXPECT_NEAR(digital, continuous, 0.02 * continuous);
}

TEST(LinearEvaluator, UnstableAndNonFiniteGainsCostALotButFinitely) {
  StepExperiment e;
  const LinearEvaluator ev(lti::TransferFunction({1.0}, {1.0, -1.0}), e);  // unstable plant
  const double c = ev(0.5, 0.0);  // closed-loop pole at +0.5
  EXPECT_TRUE(std::isfinite(c));
  EXPECT_GT(c, 1e8);
  EXPECT_TRUE(std::isfinite(ev(NAN, 1.0)));
  // Diverging earlier costs more: a slope back towards stability (pole +0.5 vs +0.1).
  EXPECT_GT(ev(0.5, 0.0), ev(0.9, 0.0));
  EXPECT_LT(ev(1.5, 0.0), 1e3);  // pole at -0.5: stable, an ordinary cost
}

TEST(LinearEvaluator, SaturationSlowsTheResponse) {
  StepExperiment e;
  const LinearEvaluator free(vehicle::paper_heave(), e);
  e.output_limit = 200.0;
  const LinearEvaluator limited(vehicle::paper_heave(), e);
  EXPECT_GT(limited(400.0, 104.0), free(400.0, 104.0));
}

TEST(NonlinearEvaluator, CostIsCloseToTheLinearModelsForSmallSteps) {
  // The calibrated vehicle behaves like eq 30 for small steps, so the costs agree roughly.
  StepExperiment e;
  e.dt = 0.02;
  const NonlinearEvaluator nl(vehicle::default_params(), vehicle::Axis::heave, e, 0.2, 1.0, vehicle::paper_yaw_mpa);
  const double c_nl = nl(400.0, 104.0);
  const double c_lin = LinearEvaluator(vehicle::paper_heave(), e)(400.0, 104.0);
  EXPECT_TRUE(std::isfinite(c_nl));
  EXPECT_NEAR(c_nl, c_lin, 0.5 * c_lin);
}

// The evaluator integrates at vehicle::fast_step (one RK4 step per 10 ms control period); its ITAE
// agrees with the 1 ms integration it replaced for the paper's gains and a pair that saturates.
TEST(NonlinearEvaluator, FastStepKeepsTheCostOfTheOneMillisecondIntegration) {
  const vehicle::VehicleParams& p = vehicle::default_params();
  ASSERT_DOUBLE_EQ(p.internal_step_s, 1e-3);
  const StepExperiment e;
  struct Case {
    vehicle::PiGains heave, yaw;
  };
  const Case cases[] = {{vehicle::paper_heave_mpa, vehicle::paper_yaw_mpa},
                        {vehicle::paper_heave_mprl, vehicle::paper_yaw_mprl},
                        {{1500.0, 400.0}, {900.0, 250.0}}};
  double worst = 0.0;
  for (const Case& c : cases) {
    for (const vehicle::Axis axis : {vehicle::Axis::heave, vehicle::Axis::yaw}) {
      const bool heave = axis == vehicle::Axis::heave;
      const vehicle::PiGains own = heave ? c.heave : c.yaw, other = heave ? c.yaw : c.heave;
      const NonlinearEvaluator fast(p, axis, e, 0.5, 1.0, other);
      const NonlinearEvaluator ref(p, axis, e, 0.5, 1.0, other, NonlinearEvaluator::Integration::configured_step);
      EXPECT_DOUBLE_EQ(fast.internal_step_s(), 0.01);
      EXPECT_DOUBLE_EQ(ref.internal_step_s(), 1e-3);
      const double cf = fast(own.kp, own.ki), cr = ref(own.kp, own.ki);
      EXPECT_NEAR(cf, cr, 0.01 * cr) << (heave ? "heave " : "yaw ") << own.kp << ", " << own.ki;
      worst = std::max(worst, std::abs(cf - cr) / cr);
    }
  }
  std::cout << "ITAE: largest relative deviation from the 1 ms integration " << worst << "\n";
}

}  // namespace
}  // namespace microrov::tune
