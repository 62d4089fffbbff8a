// The engineered cost (tune/cost.hpp): the thrusters' limits, noise, effort and the Section 5
// specs make the optimum the vehicle's, not the search box's; the paper's ITAE stays on the box.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "microrov/tune/campaign.hpp"
#include "microrov/tune/evaluator.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::tune {
namespace {

StepExperiment experiment(vehicle::Axis axis) { return engineered_experiment(axis, vehicle::default_params()); }

CampaignResult campaign(const LinearEvaluator& ev, double lo, double hi) {
  CampaignSettings s;  // MPA 50 x 50, as Table 3; two runs
  s.runs = 2;
  s.lo = lo;
  s.hi = hi;
  return run_campaign(std::cref(ev), s);
}

// Not within 0.1 % of the range from either bound, for both gains.
void expect_interior(const CampaignResult& r, double lo, double hi) {
  const double tol = 1e-3 * (hi - lo);
  EXPECT_FALSE(r.best_on_bound);
  EXPECT_GT(r.best.kp, lo + tol);
  EXPECT_LT(r.best.kp, hi - tol);
  EXPECT_GT(r.best.ki, lo + tol);
  EXPECT_LT(r.best.ki, hi - tol);
}

TEST(TuneEngineered, ParsesNamesAndScalesTheThrusterLimitPerUnitStep) {
  EXPECT_EQ(parse_cost("engineered"), Cost::engineered);
  EXPECT_STREQ(to_string(Cost::engineered), "engineered");
  EXPECT_THROW(parse_cost("engineer"), std::invalid_argument);
  const vehicle::VehicleParams p = vehicle::default_params();
  const StepExperiment h = experiment(vehicle::Axis::heave), y = experiment(vehicle::Axis::yaw);
  EXPECT_EQ(h.cost, Cost::engineered);
  EXPECT_DOUBLE_EQ(h.engineered.command_limit, p.vertical.max_command_units);
  EXPECT_DOUBLE_EQ(y.engineered.command_limit, p.rear.max_command_units);
  EXPECT_DOUBLE_EQ(h.output_limit, 500.0 / 0.5);  // a 0.5 m step through +-500 units
  EXPECT_DOUBLE_EQ(y.output_limit, 300.0 / 0.5);
  EXPECT_DOUBLE_EQ(h.engineered.noise_std, 0.02);
  EXPECT_DOUBLE_EQ(h.engineered.specs.max_settling_time_s, control::heave_specs.max_settling_time_s);
  EXPECT_DOUBLE_EQ(y.engineered.specs.max_peak_time_s, control::yaw_specs.max_peak_time_s);
}

TEST(TuneEngineered, TheCostIsItsTermsAndTheCommandSaturates) {
  const LinearEvaluator ev(vehicle::paper_heave(), experiment(vehicle::Axis::heave));
  const EngineeredTerms t = ev.engineered_terms(400.0, 150.0);
  EXPECT_DOUBLE_EQ(ev(400.0, 150.0), t.total());
  EXPECT_NEAR(t.noise, 1e4 * std::pow(400.0 * 0.02 / 500.0, 2), 1e-12);
  EXPECT_GT(t.itae, 0.0);
  EXPECT_GT(t.effort, 0.0);
  EXPECT_FALSE(t.saturated);
  EXPECT_NEAR(t.peak_command, 400.0 * 0.5 / 500.0, 1e-9);  // the proportional kick of the 0.5 m step
  // Ts of eq 30 at these gains is beyond 10 s: the spec term sees it.
  EXPECT_GT(t.settling_time_s, 10.0);
  EXPECT_GT(t.specs, 0.0);
  // kp 2000 asks 1000 units of a 0.5 m step: the thruster clamps at 500 and the integrator holds.
  const EngineeredTerms big = ev.engineered_terms(2000.0, 150.0);
  EXPECT_TRUE(big.saturated);
  EXPECT_NEAR(big.peak_command, 1.0, 1e-12);
  // The saturated ITAE is the one of control::Pi with the limit, which the plain ITAE path lacks.
  StepExperiment itae = experiment(vehicle::Axis::heave);
  itae.cost = Cost::itae;
  EXPECT_NEAR(big.itae, LinearEvaluator(vehicle::paper_heave(), itae).saturating(2000.0, 150.0), 1e-12);
}

TEST(TuneEngineered, DivergenceAndNaNStayFinite) {
  const LinearEvaluator ev(vehicle::paper_heave(), experiment(vehicle::Axis::heave));
  for (const double kp : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const double c = ev(kp, 100.0);
    EXPECT_TRUE(std::isfinite(c)) << kp;
    EXPECT_GE(c, 1e9) << kp;
  }
  // Positive feedback on the stable eq 30 is held by the thruster's limit: it does not diverge,
  // and the specs it misses make it cost far more than a working loop.
  const double wrong = ev(-400.0, 100.0);
  EXPECT_TRUE(std::isfinite(wrong));
  EXPECT_GT(wrong, 1e4 * ev(559.0, 234.0));
  // A plant that is unstable on its own diverges through the saturated command: the divergence cost.
  const LinearEvaluator unstable(lti::TransferFunction(lti::Poly{1.0}, lti::Poly{1.0, -1.0}), experiment(vehicle::Axis::heave));
  EXPECT_GE(unstable(-10.0, 1.0), 1e9);
  EXPECT_TRUE(std::isfinite(unstable(-10.0, 1.0)));
}

TEST(TuneEngineered, TheNonlinearVehicleHasTheTermsToo) {
  const vehicle::VehicleParams p = vehicle::default_params();
  StepExperiment e = experiment(vehicle::Axis::heave);
  e.horizon_s = 20.0;
  const NonlinearEvaluator ev(p, vehicle::Axis::heave, e, 0.5, 1.0, vehicle::paper_yaw_mpa);
  const EngineeredTerms t = ev.engineered_terms(400.0, 150.0);
  EXPECT_TRUE(std::isfinite(t.total()));
  EXPECT_GT(t.itae, 0.0);
  EXPECT_GT(t.noise, 0.0);
  EXPECT_DOUBLE_EQ(ev(400.0, 150.0), t.total());
}

// With wide bounds the optimum of both built-in axes is interior: the box no longer chooses.
TEST(TuneEngineered, TheBuiltInAxesHaveAnInteriorOptimumInWideBounds) {
  const LinearEvaluator heave(vehicle::paper_heave(), experiment(vehicle::Axis::heave));
  const LinearEvaluator yaw(vehicle::paper_yaw(), experiment(vehicle::Axis::yaw));
  const CampaignResult h = campaign(heave, 1.0, 2000.0), y = campaign(yaw, 1.0, 2000.0);
  expect_interior(h, 1.0, 2000.0);
  expect_interior(y, 1.0, 2000.0);
  EXPECT_NEAR(h.best.kp, 559.0, 5.0);
  EXPECT_NEAR(h.best.ki, 233.7, 5.0);
  EXPECT_NEAR(y.best.kp, 141.1, 3.0);
  EXPECT_NEAR(y.best.ki, 38.8, 2.0);
  // The specs are active (soft): met to within 2 % of their limits.
  const EngineeredTerms ht = heave.engineered_terms(h.best.kp, h.best.ki), yt = yaw.engineered_terms(y.best.kp, y.best.ki);
  EXPECT_LT(ht.settling_time_s, 1.02 * control::heave_specs.max_settling_time_s);
  EXPECT_LT(ht.overshoot_pct, control::heave_specs.max_overshoot_pct);
  EXPECT_LT(yt.peak_time_s, 1.02 * control::yaw_specs.max_peak_time_s);
  EXPECT_LT(yt.settling_time_s, control::yaw_specs.max_settling_time_s);
  EXPECT_LT(yt.overshoot_pct, control::yaw_specs.max_overshoot_pct);
}

// Table 3's boxes exclude the gains that meet the specs: heave needs kp above 400 for Ts <= 10 s,
// yaw ki below 50 for %OS <= 20 with Ts <= 5 s. The engineered optimum then sits on that bound
// with the spec term active, which says the box is the constraint.
TEST(TuneEngineered, Table3BoxesCutOffTheSpecsAndTheOptimumSaysSo) {
  const LinearEvaluator heave(vehicle::paper_heave(), experiment(vehicle::Axis::heave));
  const LinearEvaluator yaw(vehicle::paper_yaw(), experiment(vehicle::Axis::yaw));
  const CampaignResult h = campaign(heave, 20.0, 400.0), y = campaign(yaw, 50.0, 300.0);
  EXPECT_NEAR(h.best.kp, 400.0, 1e-6);
  EXPECT_GT(h.best.ki, 20.4);
  EXPECT_LT(h.best.ki, 399.6);
  EXPECT_GT(heave.engineered_terms(h.best.kp, h.best.ki).settling_time_s, control::heave_specs.max_settling_time_s);
  EXPECT_NEAR(y.best.ki, 50.0, 1e-6);
  EXPECT_GT(y.best.kp, 50.25);
  EXPECT_LT(y.best.kp, 299.75);
  EXPECT_GT(yaw.engineered_terms(y.best.kp, y.best.ki).specs, 0.0);
}

// A user plant (a second-order heave-like plant, 0.002 / (s^2 + 0.8 s + 0.2)): the engineered
// optimum is the same inside Table 3's box and the wide one; ITAE goes to the upper bound of each.
TEST(TuneEngineered, AUserPlantHasTheSameInteriorOptimumInEitherBox) {
  const lti::TransferFunction g(lti::Poly{0.002}, lti::Poly{1.0, 0.8, 0.2});
  const LinearEvaluator ev(g, experiment(vehicle::Axis::heave));
  const CampaignResult narrow = campaign(ev, 20.0, 400.0), wide = campaign(ev, 1.0, 2000.0);
  expect_interior(narrow, 20.0, 400.0);
  expect_interior(wide, 1.0, 2000.0);
  EXPECT_NEAR(narrow.best.kp, wide.best.kp, 0.5);
  EXPECT_NEAR(narrow.best.ki, wide.best.ki, 0.5);
  StepExperiment itae;
  const LinearEvaluator plain(g, itae);
  EXPECT_NEAR(campaign(plain, 20.0, 400.0).best.kp, 400.0, 1e-6);
  EXPECT_NEAR(campaign(plain, 1.0, 2000.0).best.kp, 2000.0, 1e-6);
}

// The paper's ITAE is unchanged: heave's kp on the 400 bound (Table 3).
TEST(TuneEngineered, ItaeStillPutsHeaveKpOnTheBound) {
  const LinearEvaluator ev(vehicle::paper_heave(), StepExperiment{});
  const CampaignResult r = campaign(ev, 20.0, 400.0);
  EXPECT_NEAR(r.best.kp, 400.0, 1e-6);
  EXPECT_TRUE(r.best_on_bound);
}

}  // namespace
}  // namespace microrov::tune
