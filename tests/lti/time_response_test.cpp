#include "microrov/lti/time_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "microrov/lti/error_integrals.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::lti {
namespace {

TEST(Step, FirstOrderIsExactAtTheSamples) {
  const double tau = 0.5;
  const TimeResponse r = step(TransferFunction({1.0}, {tau, 1.0}), {3.0, 0.01});
  ASSERT_EQ(r.t.size(), 301u);
  for (std::size_t k = 0; k < r.t.size(); k += 37) EXPECT_NEAR(r.y[k], 1.0 - std::exp(-r.t[k] / tau), 1e-13);
}

TEST(Step, AutomaticHorizonCoversTheSlowestMode) {
  const TransferFunction g = vehicle::paper_heave();  // slowest decay 0.2478 1/s
  const TimeGrid grid = default_time_grid(g);
  EXPECT_NEAR(grid.t_final, 7.0 / 0.2478, 0.05);
  const TimeResponse r = step(g);
  EXPECT_NEAR(r.y.back(), dcgain(g), 0.01 * dcgain(g));
  EXPECT_GE(r.t.size(), 200u);
}

TEST(Step, DiscreteModelsStepAtTheirSampleTime) {
  // y[k] for 0.5/(z - 0.5): 0, 0.5, 0.75, 0.875, ...
  const TimeResponse r = step(TransferFunction({0.5}, {1.0, -0.5}, 0.1));
  EXPECT_DOUBLE_EQ(r.t[1] - r.t[0], 0.1);
  EXPECT_DOUBLE_EQ(r.y[0], 0.0);
  EXPECT_DOUBLE_EQ(r.y[1], 0.5);
  EXPECT_DOUBLE_EQ(r.y[2], 0.75);
  EXPECT_DOUBLE_EQ(r.y[3], 0.875);
}

TEST(Impulse, ContinuousIsTheKernel) {
  const TimeResponse r = impulse(TransferFunction({3.0}, {1.0, 2.0}), {2.0, 0.01});
  for (std::size_t k = 0; k < r.t.size(); k += 23) EXPECT_NEAR(r.y[k], 3.0 * std::exp(-2.0 * r.t[k]), 1e-12);
}

TEST(Impulse, DiscreteIsAUnitAreaPulse) {
  const double ts = 0.5;
  const TimeResponse r = impulse(TransferFunction({1.0}, {1.0, -0.5}, ts), {2.0});
  EXPECT_DOUBLE_EQ(r.y[0], 0.0);
  EXPECT_DOUBLE_EQ(r.y[1], 1.0 / ts);
  EXPECT_DOUBLE_EQ(r.y[2], 0.5 / ts);
}

TEST(Lsim, FohIsExactForARampThroughAnIntegrator) {
  // 1/s driven by u = t: y = t^2 / 2. The triangle hold reproduces a ramp exactly; zoh lags.
  std::vector<double> t, u;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(0.05 * k);
    u.push_back(0.05 * k);
  }
  const TransferFunction g({1.0}, {1.0, 0.0});
  const TimeResponse foh = lsim(g, u, t, Method::foh);
  const TimeResponse zoh = lsim(g, u, t, Method::zoh);
  EXPECT_NEAR(foh.y.back(), 5.0 * 5.0 / 2.0, 1e-12);
  EXPECT_NEAR(zoh.y.back(), 5.0 * 5.0 / 2.0 - 0.5 * 0.05 * 5.0, 1e-12);
}

TEST(Lsim, SinusoidReachesTheFrequencyResponse) {
  const TransferFunction g({1.0}, {1.0, 1.0});
  const double w = 2.0, dt = 1e-3;
  std::vector<double> t, u;
  for (int k = 0; k <= 20000; ++k) {
    t.push_back(dt * k);
    u.push_back(std::sin(w * dt * k));
  }
  const TimeResponse r = lsim(g, u, t, Method::foh);
  // Steady state: |G| sin(wt + angle G), with |G| = 1/sqrt(5).
  const Complex gj = g(Complex(0.0, w));
  const double expected = std::abs(gj) * std::sin(w * t.back() + std::arg(gj));
  EXPECT_NEAR(r.y.back(), expected, 1e-6);
}

TEST(Lsim, RejectsBadTimeAndInput) {
  const TransferFunction g({1.0}, {1.0, 1.0});
  EXPECT_THROW(lsim(g, {1.0, 1.0, 1.0}, {0.0, 0.1, 0.3}), std::invalid_argument);
  EXPECT_THROW(lsim(g, {1.0, 1.0}, {0.0, 0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(lsim(g, {1.0, NAN}, {0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(lsim(TransferFunction({1.0}, {1.0, 0.5}, 0.1), {1.0, 1.0}, {0.0, 0.2}), std::invalid_argument);
  EXPECT_THROW(step(TransferFunction({1.0, 0.0}, {1.0})), std::invalid_argument);
}

TEST(ErrorIntegrals, MatchClosedForms) {
  // e = exp(-t): IAE = 1, ISE = 1/2, ITAE = 1, ITSE = 1/4 on [0, inf).
  std::vector<double> t, e;
  for (int k = 0; k <= 40000; ++k) {
    t.push_back(1e-3 * k);
    e.push_back(std::exp(-1e-3 * k));
  }
  EXPECT_NEAR(iae(t, e), 1.0, 1e-6);
  EXPECT_NEAR(ise(t, e), 0.5, 1e-6);
  EXPECT_NEAR(itae(t, e), 1.0, 1e-6);
  EXPECT_NEAR(itse(t, e), 0.25, 1e-6);
}

}  // namespace
}  // namespace microrov::lti
