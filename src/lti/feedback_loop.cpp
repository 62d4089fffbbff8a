#include "microrov/lti/feedback_loop.hpp"

#include <stdexcept>
#include <string>

#include "microrov/lti/transfer_matrix.hpp"

namespace microrov::lti {

StateSpace sensitivity(const StateSpace& loop) {
  const Eigen::Index m = loop.outputs();
  if (loop.inputs() != m) throw std::invalid_argument("sensitivity: the loop must be square");
  // e = r - L e: (I + D) e = r - C x, x' = A x + B e.
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd::Identity(m, m) + loop.d);
  if (!lu.isInvertible() || lu.rcond() < 1e-12)
    throw std::domain_error("feedback loop: I + D_P D_K is singular, the loop is not well posed");
  const Eigen::MatrixXd e = lu.inverse();
  return StateSpace(loop.a - loop.b * e * loop.c, loop.b * e, -e * loop.c, e, loop.ts);
}

FeedbackLoop feedback_loop(const StateSpace& plant, const StateSpace& controller) {
  const Eigen::Index m = plant.outputs();
  if (plant.inputs() != m)
    throw std::invalid_argument("feedback loop: the plant has " + std::to_string(plant.inputs()) + " inputs and " + std::to_string(m) + " outputs; it must be square");
  if (controller.inputs() != m || controller.outputs() != m)
    throw std::invalid_argument("feedback loop: the controller must be " + std::to_string(m) + " x " + std::to_string(m) + " to close the plant's loops, it is " +
                                std::to_string(controller.outputs()) + " x " + std::to_string(controller.inputs()));
  if (plant.ts != controller.ts) throw std::invalid_argument("feedback loop: the plant and the controller have different sample times");
  const StateSpace lo = series(controller, plant);  // L_o = P K, states [x_K; x_P]
  const StateSpace so = sensitivity(lo);
  const StateSpace si = sensitivity(series(plant, controller));  // L_i = K P
  // T_o = I - S_o: the same states, C and D negated and I added.
  Eigen::MatrixXd dt = -so.d;
  dt.diagonal().array() += 1.0;
  StateSpace to(so.a, so.b, -so.c, dt, so.ts);
  // u = K e = [C_K 0] x + D_K e, with e the output of S_o: the closed loop's own states (a series
  // connection of S_o and K would add a second copy of K's states, an integrator among them).
  Eigen::MatrixXd cu = Eigen::MatrixXd::Zero(m, so.order());
  cu.leftCols(controller.order()) = controller.c;
  cu += controller.d * so.c;
  StateSpace ks(so.a, so.b, cu, controller.d * so.d, so.ts);
  Eigen::VectorXcd ps = poles(so);
  const bool stable = is_stable(ps, so.is_discrete());
  return FeedbackLoop{si, so, std::move(to), std::move(ks), std::move(ps), stable};
}

}  // namespace microrov::lti
