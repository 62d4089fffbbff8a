// Time responses of SISO models: step, impulse and lsim. Continuous models are simulated through
// their exact discretisation (zero- or first-order hold of the input), never by numerical ODE
// integration, so the samples are exact for the held input.
#pragma once

#include <vector>

#include "microrov/lti/discretize.hpp"
#include "microrov/lti/state_space.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

struct TimeResponse {
  std::vector<double> t;  // seconds, uniform, starting at 0 (or at the first lsim time)
  std::vector<double> y;
};

struct TimeGrid {
  double t_final;  // seconds
  double dt;       // seconds
};

// 0 means "choose automatically" (as MATLAB's step does).
struct TimeOptions {
  double t_final = 0.0;
  double dt = 0.0;  // ignored for discrete models, which use their sample time
};

// Horizon long enough for the slowest stable mode to decay (7 time constants), a few growth
// times for unstable models, several periods for undamped ones; a step that resolves the fastest
// pole. Discrete models step at their sample time. At most 100 000 samples.
TimeGrid default_time_grid(const TransferFunction& sys);
TimeGrid default_time_grid(const TransferFunction& sys, const Roots& poles);  // poles known already

TimeResponse step(const TransferFunction& sys, const TimeOptions& opt = {});

// Continuous: the response to a Dirac impulse (D is ignored). Discrete: the response to a pulse of
// height 1/Ts over one sample (unit area), as MATLAB's impulse.
TimeResponse impulse(const TransferFunction& sys, const TimeOptions& opt = {});

// Response to the input samples u at the uniformly spaced times t, from rest (or from x0 for the
// state-space form). Continuous models hold u between samples with zoh (staircase) or foh
// (linear interpolation). Discrete models require t spaced by their sample time.
TimeResponse lsim(const TransferFunction& sys, const std::vector<double>& u, const std::vector<double>& t,
                  Method hold = Method::zoh);
TimeResponse lsim(const StateSpace& sys, const std::vector<double>& u, const std::vector<double>& t,
                  Method hold = Method::zoh, const Eigen::VectorXd& x0 = {});

// Uniform grid 0, dt, ..., n*dt with n*dt the first multiple not below t_final.
std::vector<double> time_vector(double t_final, double dt);

}  // namespace microrov::lti
