#include "microrov/tune/robust_cost.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "microrov/tune/campaign.hpp"
#include "microrov/tune/cost.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/uncertainty.hpp"

namespace microrov::tune {
namespace {

Aggregate cvar_at(double alpha) { return {Aggregate::Kind::cvar, alpha}; }

// Rockafellar and Uryasev's definition itself: min over t of t + sum (c - t)+ / ((1 - alpha) N),
// attained at one of the costs.
double cvar_by_definition(const std::vector<double>& c, double alpha) {
  double best = std::numeric_limits<double>::infinity();
  for (double t : c) {
    double excess = 0.0;
    for (double v : c) excess += std::max(0.0, v - t);
    best = std::min(best, t + excess / ((1.0 - alpha) * static_cast<double>(c.size())));
  }
  return best;
}

TEST(RobustCost, AggregatesMatchHandValues) {
  const std::vector<double> c{3.0, 10.0, 1.0, 4.0, 2.0};  // sorted worst first: 10 4 3 2 1
  EXPECT_DOUBLE_EQ(aggregate(c, {Aggregate::Kind::mean, 0.0}), 4.0);
  EXPECT_DOUBLE_EQ(aggregate(c, {Aggregate::Kind::worst, 0.0}), 10.0);
  EXPECT_DOUBLE_EQ(aggregate(c, cvar_at(0.0)), 4.0);
  // alpha 0.5: the worst 2.5 samples, 10 + 4 + half of 3, over 2.5.
  EXPECT_DOUBLE_EQ(aggregate(c, cvar_at(0.5)), (10.0 + 4.0 + 0.5 * 3.0) / 2.5);
  // alpha 0.9: half a sample's mass, all of it on the worst.
  EXPECT_DOUBLE_EQ(aggregate(c, cvar_at(0.9)), 10.0);
  // alpha 0.8: exactly the worst sample (1 - alpha) N = 1 despite 1 - 0.8 = 0.19999999999999996.
  EXPECT_DOUBLE_EQ(aggregate(c, cvar_at(0.8)), 10.0);
  // alpha 0.6: exactly the worst two.
  EXPECT_DOUBLE_EQ(aggregate(c, cvar_at(0.6)), 7.0);

  // N = 7, not divisible by the tail: alpha 0.5 takes 3.5 samples (7 6 5 and half of 4).
  const std::vector<double> seven{7.0, 1.0, 6.0, 2.0, 5.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(aggregate(seven, cvar_at(0.5)), (7.0 + 6.0 + 5.0 + 0.5 * 4.0) / 3.5);
  // alpha 0.9 of 7: 0.7 samples, the worst.
  EXPECT_DOUBLE_EQ(aggregate(seven, cvar_at(0.9)), 7.0);
  // alpha 0.75 of 7: 1.75 samples, 7 and three quarters of 6.
  EXPECT_DOUBLE_EQ(aggregate(seven, cvar_at(0.75)), (7.0 + 0.75 * 6.0) / 1.75);

  // N = 20, alpha 0.9: exactly the worst two (the tail 1.9999999999999996 is taken as 2).
  std::vector<double> twenty;
  for (int i = 1; i <= 20; ++i) twenty.push_back(i);
  EXPECT_DOUBLE_EQ(aggregate(twenty, cvar_at(0.9)), 19.5);
  EXPECT_DOUBLE_EQ(aggregate(twenty, cvar_at(0.5)), 15.5);  // 11..20
  EXPECT_THROW(aggregate(std::vector<double>{}, cvar_at(0.5)), std::invalid_argument);
}

TEST(RobustCost, CvarIsTheRockafellarUryasevMinimumForAnyN) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (std::size_t n : {1u, 2u, 3u, 7u, 10u, 31u, 32u, 33u}) {
    std::vector<double> c(n);
    for (double& v : c) v = u(rng);
    for (double alpha : {0.0, 0.1, 0.25, 0.5, 0.73, 0.9, 0.95, 0.99}) {
      const double want = cvar_by_definition(c, alpha);
      EXPECT_NEAR(cvar(c, alpha), want, 1e-12 * want) << "n " << n << ", alpha " << alpha;
    }
  }
}

TEST(RobustCost, CvarLimitsAreTheMeanAndTheWorst) {
  const std::vector<double> c{2.5, 9.0, 0.5, 4.0, 7.25, 1.0, 3.0, 8.0, 6.0, 5.5};
  const double mean = aggregate(c, {Aggregate::Kind::mean, 0.0});
  EXPECT_NEAR(cvar(c, 0.0), mean, 1e-15 * mean);
  EXPECT_NEAR(cvar(c, 1e-12), mean, 1e-9);
  // (1 - alpha) N <= 1 from alpha = 1 - 1/N on: the worst, exactly.
  for (double alpha : {0.9, 0.95, 0.999, 1.0 - 1e-12, std::nextafter(1.0, 0.0)}) EXPECT_EQ(cvar(c, alpha), 9.0) << alpha;
  // Non-decreasing in alpha, between the mean and the worst.
  double last = cvar(c, 0.0);
  for (int k = 1; k < 1000; ++k) {
    const double v = cvar(c, k / 1000.0);
    EXPECT_GE(v, last - 1e-12) << k;
    EXPECT_LE(v, 9.0);
    last = v;
  }
  EXPECT_THROW(cvar(c, 1.0), std::invalid_argument);
  EXPECT_THROW(cvar(c, -0.1), std::invalid_argument);
}

TEST(RobustCost, AggregateParsesFormatsAndNamesBadText) {
  EXPECT_EQ(parse_aggregate("mean").kind, Aggregate::Kind::mean);
  EXPECT_EQ(parse_aggregate("worst").kind, Aggregate::Kind::worst);
  const Aggregate a = parse_aggregate("cvar:0.9");
  EXPECT_EQ(a.kind, Aggregate::Kind::cvar);
  EXPECT_DOUBLE_EQ(a.alpha, 0.9);
  EXPECT_EQ(to_string(a), "cvar:0.9");
  EXPECT_EQ(to_string(parse_aggregate("cvar:0")), "cvar:0");
  EXPECT_EQ(to_string(parse_aggregate("worst")), "worst");
  EXPECT_EQ(to_string(parse_aggregate("mean")), "mean");
  for (const char* bad : {"median", "cvar:1.5", "cvar:1", "cvar:-0.1", "cvar:x", "cvar:", "cvar:0.9x", "cvar:nan", "CVaR:0.9", ""}) {
    try {
      parse_aggregate(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(RobustCost, DivergentSamplesCountWithTheirFiniteCost) {
  // Plants that diverge count with their divergence cost; NaN or Inf from a plant as the cost of
  // a loop diverging at once. Nothing non-finite comes out.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const RobustCost worst({[](double, double) { return 1.0; }, [](double, double) { return divergence_cost(15.0, 30.0); },
                          [nan](double, double) { return nan; }, [inf](double, double) { return inf; }},
                         {Aggregate::Kind::worst, 0.0});
  EXPECT_EQ(worst(1.0, 1.0), divergence_cost(0.0, 1.0));
  const std::vector<double> c = worst.costs(1.0, 1.0);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[1], divergence_cost(15.0, 30.0));
  EXPECT_EQ(c[2], divergence_cost(0.0, 1.0));
  for (const Aggregate& how : {Aggregate{Aggregate::Kind::mean, 0.0}, cvar_at(0.5), cvar_at(0.9)}) {
    const double v = aggregate(std::vector<double>{1.0, nan, 2.0}, how);
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, divergence_cost(0.0, 1.0) / 3.0);
  }
  // A real ensemble: a gain pair that destabilises a linear loop costs finitely.
  const std::vector<vehicle::VehicleParams> vs{vehicle::default_params()};
  const RobustCost linear(linear_plants(vs, vehicle::Axis::heave, StepExperiment{}), {Aggregate::Kind::mean, 0.0});
  const double big = linear(1e7, 1e7);
  EXPECT_TRUE(std::isfinite(big));
  EXPECT_GT(big, 1e9);
  EXPECT_THROW(RobustCost({}, {Aggregate::Kind::mean, 0.0}), std::invalid_argument);
  EXPECT_THROW(RobustCost({PlantCost{}}, {Aggregate::Kind::mean, 0.0}), std::invalid_argument);
}

TEST(RobustCost, EnsembleOfLinearisedVehiclesIsSeededAndThreadSafe) {
  const vehicle::VehicleParams nominal = vehicle::default_params();
  const vehicle::Uncertainty u = vehicle::default_uncertainty(nominal);
  const Ensemble a = make_ensemble(nominal, u, 16, 3), b = make_ensemble(nominal, u, 16, 3), c = make_ensemble(nominal, u, 16, 4);
  ASSERT_EQ(a.samples.size(), 16u);
  const RobustCost ra(linear_plants(a.vehicles(), vehicle::Axis::heave, StepExperiment{}), cvar_at(0.75));
  const RobustCost rb(linear_plants(b.vehicles(), vehicle::Axis::heave, StepExperiment{}), cvar_at(0.75));
  const RobustCost rc(linear_plants(c.vehicles(), vehicle::Axis::heave, StepExperiment{}), cvar_at(0.75));
  EXPECT_EQ(ra.costs(300.0, 100.0), rb.costs(300.0, 100.0));
  EXPECT_NE(ra.costs(300.0, 100.0), rc.costs(300.0, 100.0));
  const std::vector<double> costs = ra.costs(300.0, 100.0);
  const double mean = aggregate(costs, {Aggregate::Kind::mean, 0.0}), worst = aggregate(costs, {Aggregate::Kind::worst, 0.0});
  EXPECT_LT(mean, worst);  // the vehicles differ
  EXPECT_GE(ra(300.0, 100.0), mean);
  EXPECT_LE(ra(300.0, 100.0), worst);
  const CostSummary s = summarize(costs);
  EXPECT_EQ(s.mean, mean);
  EXPECT_EQ(s.worst, worst);
  EXPECT_LE(s.p95, worst);
  EXPECT_GE(s.p95, mean);
  // The yaw loop has its own models; the nonlinear vehicles their own evaluators.
  EXPECT_NE(RobustCost(linear_plants(a.vehicles(), vehicle::Axis::yaw, StepExperiment{}), cvar_at(0.75)).costs(200.0, 60.0), costs);
  EXPECT_EQ(nonlinear_plants(a.vehicles(), vehicle::Axis::heave, StepExperiment{}, 0.5).size(), 16u);
  // One RobustCost called from threads at once gives the serial values.
  const RobustCost copy = ra;
  std::vector<double> par(8);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < par.size(); ++t) pool.emplace_back([&, t] { par[t] = copy(100.0 + 30.0 * static_cast<double>(t), 80.0); });
  for (std::thread& t : pool) t.join();
  for (std::size_t t = 0; t < par.size(); ++t) EXPECT_EQ(par[t], ra(100.0 + 30.0 * static_cast<double>(t), 80.0));
  EXPECT_THROW(make_ensemble(nominal, u, 0, 1), std::invalid_argument);
  EXPECT_THROW(make_ensemble(nominal, vehicle::Uncertainty{}, 4, 1), std::invalid_argument);
}

TEST(RobustCost, SummaryPercentileInterpolates) {
  std::vector<double> c;
  for (int i = 0; i <= 100; ++i) c.push_back(100 - i);  // 0..100 shuffled by reversal
  const CostSummary s = summarize(c);
  EXPECT_DOUBLE_EQ(s.p95, 95.0);
  EXPECT_DOUBLE_EQ(s.worst, 100.0);
  EXPECT_DOUBLE_EQ(s.mean, 50.0);
  EXPECT_DOUBLE_EQ(summarize(std::vector<double>{1.0, 2.0}).p95, 1.95);
  EXPECT_DOUBLE_EQ(summarize(std::vector<double>{4.0}).p95, 4.0);
}

// A toy ensemble whose robust optima are known: the plant i costs |g - c_i|^2 around its own
// optimum c_i. The nominal plant's optimum is (150, 150); the mean's is the centroid of the
// c_i; the worst case's the centre of their smallest enclosing circle, here the midpoint of the
// hypotenuse of the right triangle (100, 100), (300, 100), (100, 300): (200, 200), worth the
// radius squared, 20000 (the fourth point lies inside the circle).
struct Paraboloid {
  double kp0, ki0;
  double operator()(double kp, double ki) const { return (kp - kp0) * (kp - kp0) + (ki - ki0) * (ki - ki0); }
};
std::vector<PlantCost> toy_plants() {
  return {Paraboloid{100, 100}, Paraboloid{300, 100}, Paraboloid{100, 300}, Paraboloid{150, 150}};
}

CampaignResult tune_toy(const Aggregate& how) {
  CampaignSettings s;
  s.agents = 30;
  s.iterations = 100;
  s.runs = 2;
  s.lo = 0.0;
  s.hi = 400.0;
  s.seed = 11;
  s.parallelism = Parallelism::batch;
  return run_campaign(RobustCost(toy_plants(), how), s);
}

TEST(RobustTuning, MpaFindsTheKnownRobustOptimaOfAToyEnsemble) {
  const CampaignResult worst = tune_toy({Aggregate::Kind::worst, 0.0});
  EXPECT_NEAR(worst.best.kp, 200.0, 0.5);
  EXPECT_NEAR(worst.best.ki, 200.0, 0.5);
  EXPECT_NEAR(worst.best.cost, 20000.0, 20000.0 * 1e-3);
  const CampaignResult mean = tune_toy({Aggregate::Kind::mean, 0.0});
  EXPECT_NEAR(mean.best.kp, 162.5, 0.05);
  EXPECT_NEAR(mean.best.ki, 162.5, 0.05);
  // Nominal tuning lands on the nominal plant's optimum (150, 150), where the worst plants cost
  // 150^2 + 50^2 = 25000: a quarter more than at the robust gains.
  const Paraboloid nominal{150, 150};
  const RobustCost worst_case(toy_plants(), {Aggregate::Kind::worst, 0.0});
  EXPECT_GT(worst_case(nominal.kp0, nominal.ki0), 1.2 * worst.best.cost);
  EXPECT_GT(nominal(worst.best.kp, worst.best.ki), 4000.0);  // the robust gains are not the nominal ones

  // CVaR at 0.25 of four plants is the largest mean of three of them: the three far plants'
  // mean, least at their centroid (500/3, 500/3), worth 160000/9 there (the near plant is the
  // fourth there). CVaR at 0.5, the largest mean of two, is least at (200, 200), as the worst case.
  const CampaignResult three = tune_toy(cvar_at(0.25));
  EXPECT_NEAR(three.best.kp, 500.0 / 3.0, 0.05);
  EXPECT_NEAR(three.best.ki, 500.0 / 3.0, 0.05);
  EXPECT_NEAR(three.best.cost, 160000.0 / 9.0, 1e-3);
  const CampaignResult two = tune_toy(cvar_at(0.5));
  EXPECT_NEAR(two.best.kp, 200.0, 0.5);
  EXPECT_NEAR(two.best.ki, 200.0, 0.5);

  // CVaR at 0.4, a fractional tail (2.4 plants): against a fine grid refined around its best.
  const Aggregate frac = cvar_at(0.4);
  const RobustCost cv(toy_plants(), frac);
  double gkp = 0.0, gki = 0.0, gbest = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 400; ++i)
    for (int j = 0; j <= 400; ++j)
      if (const double v = cv(i, j); v < gbest) {
        gbest = v;
        gkp = i;
        gki = j;
      }
  const double ckp = gkp, cki = gki;
  for (int i = -100; i <= 100; ++i)
    for (int j = -100; j <= 100; ++j)
      if (const double v = cv(ckp + i * 0.01, cki + j * 0.01); v < gbest) {
        gbest = v;
        gkp = ckp + i * 0.01;
        gki = cki + j * 0.01;
      }
  const CampaignResult tail = tune_toy(frac);
  EXPECT_LE(tail.best.cost, gbest * (1.0 + 1e-4));
  EXPECT_NEAR(tail.best.kp, gkp, 0.5);
  EXPECT_NEAR(tail.best.ki, gki, 0.5);
}

}  // namespace
}  // namespace microrov::tune
