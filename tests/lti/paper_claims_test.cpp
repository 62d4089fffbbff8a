// Claims of docs/paper-notes.md, "What limits robustness in the paper's models": the heave/yaw
// closed loop with the coupling factors into the two SISO loops, and eq 32 with its numerator
// corrected to a2 (kp s + ki). Reference values from Octave 7 with the control package 3.4
// (pole, feedback, step on a 1e-4 s grid).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "microrov/lti/interconnect.hpp"
#include "microrov/lti/pid.hpp"
#include "microrov/lti/state_space.hpp"
#include "microrov/lti/step_info.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace microrov::lti {
namespace {

struct Gains {
  double kp_h, ki_h, kp_y, ki_y;
};

// Closed loop of the lower-triangular plant [z/F_t, 0; psi/F_t, psi/F_diff] with the diagonal PI
// pair and the feed-forward F_diff += ff * u_heave, assembled in state space (plant blocks in
// controllable canonical form, one integrator per loop), references zero.
Eigen::MatrixXd triangular_closed_loop(const TransferFunction& heave, const TransferFunction& coupling,
                                       const TransferFunction& yaw, const Gains& g, double ff) {
  const StateSpace p1 = tf2ss(heave), p2 = tf2ss(coupling), p3 = tf2ss(yaw);
  for (const StateSpace* p : {&p1, &p2, &p3}) EXPECT_DOUBLE_EQ(p->d(0, 0), 0.0);  // strictly proper
  const Eigen::Index n1 = p1.order(), n2 = p2.order(), n3 = p3.order(), n = n1 + n2 + n3 + 2;
  const Eigen::Index i1 = 0, i2 = n1, i3 = n1 + n2, ih = n - 2, iy = n - 1;
  // u_h = -kp_h z + ki_h xi_h;  u_y = ff u_h - kp_y psi + ki_y xi_y;  xi' = -(output).
  Eigen::RowVectorXd uh = Eigen::RowVectorXd::Zero(n), uy = Eigen::RowVectorXd::Zero(n);
  uh.segment(i1, n1) = -g.kp_h * p1.c;
  uh(ih) = g.ki_h;
  uy = ff * uh;
  uy.segment(i2, n2) += -g.kp_y * p2.c;
  uy.segment(i3, n3) += -g.kp_y * p3.c;
  uy(iy) += g.ki_y;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  a.block(i1, i1, n1, n1) = p1.a;
  a.block(i2, i2, n2, n2) = p2.a;
  a.block(i3, i3, n3, n3) = p3.a;
  a.block(i1, 0, n1, n) += p1.b * uh;
  a.block(i2, 0, n2, n) += p2.b * uh;
  a.block(i3, 0, n3, n) += p3.b * uy;
  a.block(ih, i1, 1, n1) = -p1.c;
  a.block(iy, i2, 1, n2) = -p2.c;
  a.block(iy, i3, 1, n3) = -p3.c;
  return a;
}

Poly characteristic_polynomial(const Eigen::MatrixXd& a) {
  const Eigen::VectorXcd ev = a.eigenvalues();
  Roots r(ev.data(), ev.data() + ev.size());
  Poly p = poly(r);
  return p;
}

TEST(PaperClaims, TriangularClosedLoopFactorsIntoTheSisoLoops) {
  using namespace vehicle;
  const double ff = -dcgain(paper_coupled_tf()) / dcgain(paper_yaw());  // -0.0953, the static decoupler
  for (const Gains& g : {Gains{550, 120, 230, 90}, Gains{400, 104, 270, 68}}) {
    const Poly heave = feedback(pid(g.kp_h, g.ki_h) * paper_heave(), 1.0).den();
    const Poly yaw = feedback(pid(g.kp_y, g.ki_y) * paper_yaw(), 1.0).den();
    for (const TransferFunction& coupling : {paper_coupled_tf(), paper_coupled_armax()}) {
      const Poly expected = polymul(polymul(heave, yaw), coupling.den());
      for (double k : {0.0, ff}) {
        const Poly got = characteristic_polynomial(triangular_closed_loop(paper_heave(), coupling, paper_yaw(), g, k));
        ASSERT_EQ(got.size(), expected.size());
        for (std::size_t i = 0; i < got.size(); ++i)
          EXPECT_NEAR(got[i], expected[i], 1e-9 * std::max(1.0, std::abs(expected[i]))) << "s^" << got.size() - 1 - i;
      }
    }
  }
}

TEST(PaperClaims, Eq32WithTheZeroRestored) {
  // Eq 32 with a2 (kp s + ki) in the numerator: the PI loop around 0.01394 / (s^2 + 2.08 s + 0.4681),
  // not around eq 29. It reproduces Table 4's MPA Ts and %OS, not its peak times.
  const double a2 = 0.01394, b2 = 2.08, c2 = 0.4681;
  struct Case {
    double kp, ki, tp, ts, os;
  };
  for (const Case& c : {Case{230, 90, 2.0365, 3.4534, 23.5235}, Case{270, 68, 1.8341, 4.2799, 18.4976}}) {
    const TransferFunction t({a2 * c.kp, a2 * c.ki}, {1.0, b2, c2 + a2 * c.kp, a2 * c.ki});
    const StepInfo s = step_info(t);
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s.peak_time, c.tp, 2e-3) << c.kp;
    EXPECT_NEAR(s.settling_time, c.ts, 2e-3) << c.kp;
    EXPECT_NEAR(s.overshoot, c.os, 1e-2) << c.kp;
    EXPECT_NEAR(s.steady_state, 1.0, 1e-12);
    // As printed, a2 (kp + ki) over the same denominator: no zero, a DC gain of (kp + ki) / ki and
    // a monotone step, so no peak time or overshoot to compare with Table 4 at all.
    const StepInfo printed = step_info(TransferFunction({a2 * (c.kp + c.ki)}, t.den()));
    ASSERT_TRUE(printed.ok());
    EXPECT_NEAR(printed.steady_state, (c.kp + c.ki) / c.ki, 1e-9);
    EXPECT_NEAR(printed.overshoot, 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace microrov::lti
