// One-call analysis of a unity-feedback loop C(s) G(s): what a control engineer reads off first
// (closed-loop poles, step characteristics, margins). Used by `microrov analyze` and the tables.
#pragma once

#include "microrov/lti/margin.hpp"
#include "microrov/lti/step_info.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

struct LoopAnalysis {
  TransferFunction open_loop;    // L = C G
  TransferFunction closed_loop;  // T = L / (1 + L)
  Roots closed_loop_poles;
  bool closed_loop_stable;
  Margins margins;               // of L
  StepInfo step;                 // of T (status says when it is unstable or does not settle)
};

LoopAnalysis analyze_loop(const TransferFunction& plant, const TransferFunction& controller,
                          const StepInfoOptions& opt = {});

// ITAE of the unit-step error 1 - y(t) of T over [0, horizon], sampled at dt (the model's sample
// time when discrete).
double step_itae(const TransferFunction& closed_loop, double horizon, double dt);

}  // namespace microrov::lti
