// The performance requirements of the paper's Section 5 as data, and a checker that says which
// criterion is met or missed. Freestanding C++14.
#ifndef MICROROV_CONTROL_SPECS_HPP
#define MICROROV_CONTROL_SPECS_HPP

namespace microrov {
namespace control {

// A gain margin at least this large counts as infinite (no phase crossover); 1e30 fits a 32-bit
// AVR double.
constexpr double infinite_margin_db = 1e30;

struct AxisSpecs {
  double max_peak_time_s;
  double max_overshoot_pct;
  double max_settling_time_s;  // 2 % band
  // Margins required of this loop: the paper asks for an infinite gain margin on each axis (and
  // 60 deg of phase margin on at least one of the two, phase_margin_rule below, so none per axis).
  double min_gain_margin_db = infinite_margin_db;
  double min_phase_margin_deg = 0.0;
};

// Section 5: yaw Tp <= 3 s, %OS <= 20, Ts < 5 s; heave Tp <= 5 s, %OS <= 25, Ts < 10 s;
// infinite gain margin; phase margin >= 60 deg in at least one DoF.
constexpr AxisSpecs heave_specs{5.0, 25.0, 10.0};
constexpr AxisSpecs yaw_specs{3.0, 20.0, 5.0};
constexpr double min_phase_margin_deg = 60.0;

struct AxisPerformance {
  bool stable;
  double peak_time_s;
  double overshoot_pct;
  double settling_time_s;
  double gain_margin_db;  // +inf (or >= 1e30) when there is no phase crossover
  double phase_margin_deg;
};

struct AxisVerdict {
  bool stable;
  bool peak_time;
  bool overshoot;
  bool settling_time;
  bool gain_margin;           // meets the spec's minimum (the paper's: infinite)
  bool phase_margin;          // >= 60 deg on this axis (the paper's joint rule: phase_margin_rule)
  bool required_phase_margin; // meets the spec's own minimum on this axis
  bool all() const { return stable && peak_time && overshoot && settling_time && gain_margin && required_phase_margin; }
};

inline AxisVerdict check(const AxisPerformance& p, const AxisSpecs& s) {
  AxisVerdict v;
  v.stable = p.stable;
  v.peak_time = p.stable && p.peak_time_s <= s.max_peak_time_s;
  v.overshoot = p.stable && p.overshoot_pct <= s.max_overshoot_pct;
  v.settling_time = p.stable && p.settling_time_s <= s.max_settling_time_s;
  v.gain_margin = p.stable && p.gain_margin_db >= (s.min_gain_margin_db < infinite_margin_db ? s.min_gain_margin_db : infinite_margin_db);
  v.phase_margin = p.stable && p.phase_margin_deg >= min_phase_margin_deg;
  v.required_phase_margin = p.stable && p.phase_margin_deg >= s.min_phase_margin_deg;
  return v;
}

// The phase-margin rule of Section 5 holds for the vehicle when at least one axis has 60 deg.
inline bool phase_margin_rule(const AxisVerdict& heave, const AxisVerdict& yaw) { return heave.phase_margin || yaw.phase_margin; }

}  // namespace control
}  // namespace microrov

#endif
