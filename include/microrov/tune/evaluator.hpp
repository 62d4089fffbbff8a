// Closed-loop cost of a PI gain pair on a unit step: what the optimisers minimise.
// Both evaluators run the controller that is deployed (control::Pi at the control period).
#pragma once

#include <limits>
#include <vector>

#include "microrov/lti/transfer_function.hpp"
#include "microrov/tune/cost.hpp"
#include "microrov/vehicle/params.hpp"
#include "microrov/vehicle/scenario.hpp"

namespace microrov::tune {

struct StepExperiment {
  double horizon_s = 30.0;
  double dt = 0.01;  // control period (100 Hz)
  Cost cost = Cost::itae;
  double output_limit = std::numeric_limits<double>::infinity();  // |u| limit (saturation)
  EngineeredCost engineered;  // the settings of Cost::engineered (the other costs ignore them)
};

// The engineered cost's experiment for one axis of a vehicle: the step flown (0.5 m or 0.5 rad),
// the thruster's range (heave: the vertical thruster's, yaw: the rear pair's differential) as the
// output limit per unit step (command_limit / step), the sensor noise (depth sensor; heading
// integrated from the gyro: its noise over one gyro sample) and the axis's Section 5 specs.
StepExperiment engineered_experiment(vehicle::Axis axis, const vehicle::VehicleParams& p, StepExperiment base = {});

// The plant (continuous, proper) discretised exactly with a zero-order hold at the control period,
// in closed loop with the digital PI: the fast path (a few microseconds per evaluation).
class LinearEvaluator {
 public:
  LinearEvaluator(const lti::TransferFunction& plant, const StepExperiment& e);
  double operator()(double kp, double ki) const;
  // The same cost through control::Pi step by step (the path taken with an output limit); equal
  // to operator() to rounding when nothing saturates. With Cost::engineered: its ITAE term.
  double saturating(double kp, double ki) const;
  // The closed-loop unit-step response (t, y) and the controller output u.
  void response(double kp, double ki, std::vector<double>& t, std::vector<double>& y, std::vector<double>& u) const;
  const StepExperiment& experiment() const { return e_; }
  // The engineered cost's terms at (kp, ki) (whatever the experiment's cost; the settings are
  // e.engineered and the output limit).
  EngineeredTerms engineered_terms(double kp, double ki) const;

 private:
  template <class Sink>
  double run(double kp, double ki, Sink&& sink) const;
  StepExperiment e_;
  int n_ = 0;
  std::vector<double> a_, b_, c_;  // row-major n x n, n, n
  double d_ = 0.0;
};

// The nonlinear vehicle (saturation, dead band, drag, tether, coupling; sensors ideal so that the
// cost is deterministic) trimmed at depth, with a step of `step` (m or rad) on one axis; the error
// is normalised by the step so that costs compare with the linear evaluator's unit step.
class NonlinearEvaluator {
 public:
  // The vehicle is integrated at vehicle::fast_step (one RK4 step per control period on the
  // built-in vehicle; the costs agree with the 1 ms integration to 1e-6) or, for reference, at the
  // step its parameters give.
  enum class Integration { fast_step, configured_step };

  NonlinearEvaluator(const vehicle::VehicleParams& p, vehicle::Axis axis, const StepExperiment& e, double step,
                     double depth_m = 1.0, vehicle::PiGains other_loop = {0.0, 0.0},
                     Integration integration = Integration::fast_step);
  double operator()(double kp, double ki) const;
  // The engineered cost's terms at (kp, ki), normalised by the step and the axis's command limit.
  EngineeredTerms engineered_terms(double kp, double ki) const;
  double internal_step_s() const { return p_.internal_step_s; }

 private:
  template <class Sink>
  double run(double kp, double ki, Sink&& sink) const;
  vehicle::VehicleParams p_;
  vehicle::Axis axis_;
  StepExperiment e_;
  double step_, depth_;
  vehicle::PiGains other_;
};

}  // namespace microrov::tune
