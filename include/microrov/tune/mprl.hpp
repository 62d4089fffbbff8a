// The multi-parameter root locus (MPRL) of the paper's Section 5: closed-loop poles and step
// characteristics over a grid of (kp, ki), the contours of the specifications (Figs 15-16), and
// the gains that meet the specifications with the most margin.
#pragma once

#include <optional>
#include <vector>

#include "microrov/control/specs.hpp"
#include "microrov/lti/transfer_function.hpp"

namespace microrov::tune {

struct GridPoint {
  double kp, ki;
  bool stable;
  double peak_time, settling_time, overshoot;  // meaningful when stable and settled
  double phase_margin_deg, gain_margin_db;
  double damping;  // of the least-damped closed-loop pole (1 for real poles)
  double slack;    // min over Tp, Ts, %OS (and the margins the specs ask) of the relative slack: > 0 meets all
};

struct Contour {
  const char* quantity;  // "peak_time", "settling_time", "overshoot"
  double level;
  std::vector<std::vector<std::pair<double, double>>> lines;  // polylines in (kp, ki)
};

struct MprlResult {
  std::vector<double> kp_values, ki_values;
  std::vector<GridPoint> grid;  // kp-major: grid[i * ki_values.size() + j]
  std::vector<Contour> contours;
  GridPoint choice;             // see mprl()
  double max_slack;             // the most slack on the grid
  bool feasible;                // some grid point meets Tp, Ts and %OS
};

struct MprlOptions {
  double kp_lo = 20.0, kp_hi = 1000.0, ki_lo = 1.0, ki_hi = 300.0;
  unsigned kp_steps = 60, ki_steps = 60;
  control::AxisSpecs specs = control::heave_specs;
  // The choice must meet every spec with at least this relative margin (or half the grid's
  // best margin, when that is smaller).
  double min_slack = 0.10;
};

// The choice: among the grid points that meet every spec with the required margin, the one with
// the lowest gains (least kp/kp_hi + ki/ki_hi: the least control effort and noise gain for the
// specs; more slack always wants more gain, which the thrusters do not have). With no feasible
// point, the point with the most slack.
MprlResult mprl(const lti::TransferFunction& plant, const MprlOptions& opt);

// Marching squares on a kp-major grid of values: the polylines where value == level.
std::vector<std::vector<std::pair<double, double>>> contour_lines(const std::vector<double>& xs, const std::vector<double>& ys,
                                                                  const std::vector<double>& values, double level);

}  // namespace microrov::tune
