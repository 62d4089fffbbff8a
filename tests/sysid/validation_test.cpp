// compare, resid, predict, the information criteria and d2c, against values worked out by hand
// and against MATLAB's documented numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "microrov/lti/lti.hpp"
#include "microrov/sysid/arx.hpp"
#include "microrov/sysid/compare.hpp"
#include "microrov/sysid/continuous.hpp"
#include "microrov/sysid/criteria.hpp"
#include "microrov/sysid/order_selection.hpp"
#include "microrov/sysid/predict.hpp"
#include "microrov/sysid/resid.hpp"
#include "test_data.hpp"

namespace microrov::sysid {
namespace {

TEST(FitPercent, HandComputed) {
  // mean 2.5; |y - yhat| = 1; |y - mean| = sqrt(2.25 + 0.25 + 0.25 + 2.25) = sqrt(5).
  EXPECT_NEAR(fit_percent({1, 2, 3, 4}, {1, 2, 3, 5}), 100.0 * (1.0 - 1.0 / std::sqrt(5.0)), 1e-12);
  EXPECT_DOUBLE_EQ(fit_percent({1, 2, 3, 4}, {1, 2, 3, 4}), 100.0);
  EXPECT_DOUBLE_EQ(fit_percent({1, 2, 3, 4}, {2.5, 2.5, 2.5, 2.5}), 0.0);  // the mean itself
  EXPECT_LT(fit_percent({1, 2, 3, 4}, {4, 3, 2, 1}), 0.0);                  // worse than the mean
  EXPECT_THROW(fit_percent({2, 2, 2}, {1, 2, 3}), std::invalid_argument);  // undefined, not NaN
  EXPECT_THROW(fit_percent({1, 2}, {1}), std::invalid_argument);
}

// e = [1 -1 2 0 -2 1], u = [1 1 -1 -1 1 -1], N = 6, M = 2:
//   R_e = [11 -5 -2]/6, R_u = [6 -1 -2]/6
//   acf = [1, -5/11, -2/11], band 2.58/sqrt(6) = 1.05328
//   P = R_e(0)R_u(0) + 2 (R_e(1)R_u(1) + R_e(2)R_u(2)) = 11/6 + 2 (5 + 4)/36 = 7/3
//   ccf band = 2.58 sqrt(P/6) / sqrt(R_e(0)R_u(0)) = 2.58 sqrt(7/18) / sqrt(11/6) = 1.18826
//   sum_t e(t+k) u(t) for k = -2..2: [2 2 -5 4 3], divided by 6 sqrt(11/6)
TEST(Resid, BandsAndCorrelationsHandComputed) {
  ResidOptions o;
  o.max_lag = 2;
  const ResidResult r = resid({1, -1, 2, 0, -2, 1}, {{1, 1, -1, -1, 1, -1}}, o);
  EXPECT_EQ(r.lags, (std::vector<int>{-2, -1, 0, 1, 2}));
  EXPECT_NEAR(r.acf_bound, 2.58 / std::sqrt(6.0), 1e-12);
  const std::vector<double> acf{-2.0 / 11, -5.0 / 11, 1.0, -5.0 / 11, -2.0 / 11};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(r.acf[k], acf[k], 1e-12);
  EXPECT_NEAR(r.ccf_bound[0], 2.58 * std::sqrt(7.0 / 18.0) / std::sqrt(11.0 / 6.0), 1e-12);
  const double norm = 6.0 * std::sqrt(11.0 / 6.0);
  const std::vector<double> ccf{2 / norm, 2 / norm, -5 / norm, 4 / norm, 3 / norm};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(r.ccf[0][k], ccf[k], 1e-12);
  EXPECT_TRUE(r.acf_pass);
  EXPECT_TRUE(r.ccf_pass);
  EXPECT_NEAR(r.max_abs_acf, 5.0 / 11.0, 1e-12);

  // Residuals equal to a white input: the CCF is 1 at lag 0, far outside, and ~0 elsewhere.
  const std::vector<double> w = testing::white(400, 9);
  const ResidResult f = resid(w, {w});
  EXPECT_NEAR(f.ccf[0][25], 1.0, 1e-12);
  EXPECT_FALSE(f.ccf_pass);
  EXPECT_EQ(f.ccf_violations_positive[0], f.ccf_violations[0]);
  EXPECT_GE(f.ccf_violations[0], 1);
  // Slowly varying residuals fail the whiteness test.
  std::vector<double> slow(200);
  for (std::size_t k = 0; k < slow.size(); ++k) slow[k] = std::sin(0.05 * static_cast<double>(k));
  const ResidResult s = resid(slow, {testing::white(200, 3)});
  EXPECT_FALSE(s.acf_pass);
  EXPECT_EQ(s.acf_violations, 25);
  EXPECT_THROW(resid({0, 0, 0, 0, 0}, {{1, 2, 3, 4, 5}}, o), std::invalid_argument);
  EXPECT_THROW(resid({1, 2}, {{1, 2}}), std::invalid_argument);  // fewer samples than lags
}

// The bands have the stated level: for white residuals independent of a coloured input, each
// lag is outside with probability 1 %, so a record fails the 25-lag ACF test with probability
// 1 - 0.99^25 = 22 % and the 51-lag CCF test with 40 % (lags nearly independent). Over 100
// records: 22 +/- 4 and 40 +/- 5. A 95 % band (z = 1.96) would fail about 72 and 92.
TEST(Resid, BandsHaveTheirStatedLevel) {
  int acf_fail = 0, ccf_fail = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const ResidResult r = resid(testing::white(2000, seed), {random_binary(1.0, 5, 2000, seed + 100)});
    acf_fail += !r.acf_pass;
    ccf_fail += !r.ccf_pass;
  }
  RecordProperty("acf_failures_of_100", acf_fail);
  RecordProperty("ccf_failures_of_100", ccf_fail);
  EXPECT_GE(acf_fail, 10);
  EXPECT_LE(acf_fail, 35);
  EXPECT_GE(ccf_fail, 25);
  EXPECT_LE(ccf_fail, 56);
}

// MATLAB's tfest(z1, 2) documentation example (iddata1, N = 300): MSE 1.6575, FPE 1.7252,
// nAIC 0.5453, AIC 1015.0, AICc 1015.3, BIC 1037.2 with d = 6. The printed MSE is rounded
// (+/- 5e-5), which moves N log V by +/- 0.009: the tolerances are the printed half-unit plus that.
TEST(Criteria, ReproduceMatlabsReportedNumbers) {
  const Criteria c = criteria(1.6575, 300, 6);
  EXPECT_NEAR(c.fpe, 1.7252, 5e-5 + 6e-5);
  EXPECT_NEAR(c.naic, 0.5453, 5e-5 + 3e-5);
  EXPECT_NEAR(c.aic, 1015.0, 0.05 + 0.01);
  EXPECT_NEAR(c.aicc, 1015.3, 0.05 + 0.01);
  EXPECT_NEAR(c.bic, 1037.2, 0.05 + 0.01);
  EXPECT_THROW(criteria(1.0, 5, 4), std::invalid_argument);
}

TEST(Predict, KStepPredictionOfAnAutoregression) {
  // y(t) = 0.9 y(t-1) + e(t): yhat(t | t-K) = 0.9^K y(t-K).
  PolyModel m = PolyModel::with_orders(Structure::arx, 1, {1}, 0, {}, {1}, 1.0);
  m.a = {1.0, -0.9};
  m.b = {{0.0, 0.0}};
  const std::vector<double> y = filter({1.0}, m.a, testing::white(200, 4));
  const IdData d(testing::white(200, 5), y, 1.0);
  for (int k : {1, 2, 5}) {
    const std::vector<double> p = predict(m, d, k, InitialCondition::zero);
    for (std::size_t t = static_cast<std::size_t>(k); t < y.size(); ++t)
      ASSERT_NEAR(p[t], std::pow(0.9, k) * y[t - static_cast<std::size_t>(k)], 1e-12) << "K = " << k << ", t = " << t;
  }
  // MA(1): y = e + 0.5 e(t-1) is unpredictable two steps ahead.
  PolyModel ma = PolyModel::with_orders(Structure::armax, 0, {1}, 1, {}, {1}, 1.0);
  ma.c = {1.0, 0.5};
  const IdData dm(testing::white(100, 6), filter(ma.c, {1.0}, testing::white(100, 7)), 1.0);
  for (double v : predict(ma, dm, 2, InitialCondition::zero)) EXPECT_NEAR(v, 0.0, 1e-15);
  // One step ahead it recovers e(t-1) exactly.
  const std::vector<double> e = prediction_errors(ma, dm, InitialCondition::zero);
  const std::vector<double> e_true = testing::white(100, 7);
  for (std::size_t t = 0; t < e.size(); ++t) EXPECT_NEAR(e[t], e_true[t], 1e-12);
  EXPECT_THROW(predict(ma, dm, 0), std::invalid_argument);
}

TEST(Compare, SimulationWithEstimatedInitialConditions) {
  // The system has been running before the record starts: a zero start misfits the beginning.
  const Poly a{1.0, -1.5, 0.7}, b{0.0, 1.0, 0.5};
  const std::vector<double> u_all = random_binary(1.0, 4, 600, 8);
  const std::vector<double> y_all = filter(b, a, u_all);
  const IdData d(std::vector<double>(u_all.begin() + 100, u_all.end()), std::vector<double>(y_all.begin() + 100, y_all.end()), 1.0);
  PolyModel m = PolyModel::with_orders(Structure::arx, 2, {2}, 0, {}, {1}, 1.0);
  m.a = a;
  m.b = {b};
  EXPECT_NEAR(compare(m, d).fit_pct, 100.0, 1e-8);
  EXPECT_LT(compare(m, d, infinite_horizon, InitialCondition::zero).fit_pct, 99.0);
  EXPECT_NEAR(compare(m, d, 3).fit_pct, 100.0, 1e-8);
  const std::vector<double> s = simulate(m, {u_all});
  for (std::size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(s[k], y_all[k], 1e-12);
}

TEST(ToContinuous, InvertsTheZeroOrderHoldOfEq30) {
  const lti::TransferFunction g({0.001124, 0.0007853}, {1.0, 0.4956, 0.1273});
  const lti::TransferFunction gd = lti::c2d(g, 0.02);
  PolyModel m = PolyModel::with_orders(Structure::arx, 2, {2}, 0, {}, {1}, 0.02);
  m.a = gd.den_z_inverse();
  m.b = {gd.num_z_inverse()};
  const ContinuousModel c = to_continuous(m);
  EXPECT_FALSE(c.states_added);
  EXPECT_DOUBLE_EQ(c.iodelay_s, 0.0);
  ASSERT_EQ(c.tf.den().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(c.tf.den()[k], g.den()[k], 1e-9);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(c.tf.num()[c.tf.num().size() - 2 + k], g.num()[k], 1e-9);

  // Three samples of delay: one is the hold's own, two become a 0.04 s dead time.
  m.b = {{0.0, 0.0, 0.0, gd.num_z_inverse()[1], gd.num_z_inverse()[2]}};
  m.nk = {3};
  EXPECT_NEAR(to_continuous(m).iodelay_s, 0.04, 1e-15);
  // A negative real pole needs a complex pair (MATLAB increases the order).
  PolyModel neg = PolyModel::with_orders(Structure::arx, 1, {1}, 0, {}, {1}, 0.1);
  neg.a = {1.0, 0.5};
  neg.b = {{0.0, 1.0}};
  EXPECT_TRUE(to_continuous(neg).states_added);
  // The poles at z = 0 of an FIR model are a moving average, not a delay: no continuous equivalent.
  PolyModel fir = PolyModel::with_orders(Structure::arx, 0, {2}, 0, {}, {1}, 0.1);
  fir.b = {{0.0, 1.0, 0.5}};
  EXPECT_THROW(to_continuous(fir), std::domain_error);
}

TEST(ToContinuous, APoleAtTheOriginBeyondTheInputDelayIsOneMoreSampleOfDelay) {
  // arx [1 2 2]: B = {0, 0, b1, b2} reaches one sample further back than A, so G(z) =
  // z^-2 (b1 z + b2) / (z + a1): (nk - 1) Ts from nk and Ts from the pole at z = 0, before a
  // biproper first-order model. c2d of it with the dead time gives G back.
  PolyModel m = PolyModel::with_orders(Structure::arx, 1, {2}, 0, {}, {2}, 0.1);
  m.a = {1.0, -0.6};
  m.b = {{0.0, 0.0, 0.5, 0.2}};
  const ContinuousModel c = to_continuous(m);
  EXPECT_NEAR(c.iodelay_s, 0.2, 1e-15);
  EXPECT_EQ(c.tf.order(), 1);
  EXPECT_FALSE(c.states_added);
  const lti::TransferFunction back = lti::c2d(lti::DelayedTransferFunction{c.tf, c.iodelay_s}, 0.1);
  EXPECT_LE(lti::coefficient_mismatch(back, m.input_tf(0)), 1e-12);
}

TEST(OrderSelection, FindsTheTrueArxOrders) {
  const Poly a{1.0, -1.5, 0.7}, b{0.0, 1.0, 0.5};
  const IdData est = testing::armax_data(a, b, {1.0}, 1500, 10.0, 31, 1.0, 1, nullptr);
  const IdData val = testing::armax_data(a, b, {1.0}, 1500, 10.0, 32, 1.0, 1, nullptr);
  const std::vector<OrderRange> ranges{{1, 4}, {1, 3}, {1, 2}};
  const std::vector<OrderCandidate> bic = select_order(ModelType::arx, est, &val, ranges, Criterion::bic);
  ASSERT_EQ(bic.size(), 24u);
  EXPECT_EQ(bic.front().orders, (std::vector<int>{2, 2, 1}));
  EXPECT_TRUE(bic.front().validation_fit_pct.has_value());
  for (std::size_t k = 1; k < bic.size(); ++k) EXPECT_LE(bic[k - 1].criteria.bic, bic[k].criteria.bic);
  // The true structure beats every model with too few poles or the wrong delay on validation data.
  const std::vector<OrderCandidate> v = select_order(ModelType::arx, est, &val, ranges, Criterion::validation);
  double true_fit = 0.0, best_wrong = -1e9;
  for (const OrderCandidate& c : v) {
    if (c.orders == std::vector<int>{2, 2, 1}) true_fit = *c.validation_fit_pct;
    if (c.orders[0] < 2 || c.orders[2] != 1) best_wrong = std::max(best_wrong, *c.validation_fit_pct);
  }
  EXPECT_GT(true_fit, best_wrong);
  EXPECT_THROW(select_order(ModelType::arx, est, nullptr, ranges, Criterion::validation), std::invalid_argument);
  EXPECT_THROW(select_order(ModelType::arx, est, nullptr, {{3, 1}, {1, 1}, {1, 1}}), std::invalid_argument);
}

// ARX data: models with too few poles fail the residual tests; the residual criterion puts the
// passing models first, the smallest first. (The truth itself fails now and then: each of the
// 76 lags is a 1 % test, so even a true model has about an even chance of one lag outside.)
TEST(OrderSelection, ResidualCriterionPrefersTheSmallestModelThatPassesBothTests) {
  const Poly a{1.0, -1.5, 0.7}, b{0.0, 1.0, 0.5};
  const IdData est = testing::armax_data(a, b, {1.0}, 2000, 10.0, 41, 1.0, 1, nullptr);
  const std::vector<OrderCandidate> r = select_order(ModelType::arx, est, nullptr, {{1, 4}, {1, 3}, {1, 2}}, Criterion::residuals);
  ASSERT_TRUE(r.front().resid_pass);
  EXPECT_GE(r.front().parameters, 4u);  // no model smaller than the truth (na 2, nb 2) passes
  for (const OrderCandidate& c : r) {
    if (c.orders[0] == 1) {
      EXPECT_FALSE(c.resid_pass) << "one pole cannot whiten second-order data";
    }
  }
  bool failing = false;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (!r[k].resid_pass) {
      failing = true;
      continue;
    }
    EXPECT_FALSE(failing) << "a passing candidate after a failing one at " << k;
    if (k > 0) {
      EXPECT_LE(r[k - 1].parameters, r[k].parameters);
    }
  }
  EXPECT_TRUE(failing);  // too few poles or the wrong delay fail
  EXPECT_EQ(parse_criterion("residuals"), Criterion::residuals);
}

}  // namespace
}  // namespace microrov::sysid
