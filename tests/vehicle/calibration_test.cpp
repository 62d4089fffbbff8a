// The default vehicle is the paper's vehicle: small-signal and noise-free, the nonlinear
// simulator reproduces the paper's identified models in the paper's input units, with the fit
// of MATLAB's compare on a multistep input like Fig 5.
#include <gtest/gtest.h>

#include "fit.hpp"
#include "microrov/lti/time_response.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/linearize.hpp"
#include "microrov/vehicle/paper_models.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::vehicle {
namespace {

using testing::fit_percent;

struct Fits {
  double heave, yaw, coupled;
};

Fits calibration_fits(std::uint64_t pattern_seed) {
  VehicleParams p = default_params();
  p.depth_sensor.enabled = false;
  p.gyro.enabled = false;
  OpenLoopOptions o;
  o.depth_m = 1.0;
  o.excitation.seed = pattern_seed;
  o.excitation.duration_s = 180.0;
  Fits f{};
  for (Axis axis : {Axis::heave, Axis::yaw}) {
    o.axis = axis;
    o.excitation.amplitude = axis == Axis::heave ? 10.0 : 25.0;  // small signal, clear of the rear dead band
    Simulator sim(p, 1);
    const Record r = run_open_loop(sim, p, o);
    const std::vector<double>& t = r.column("t");
    const std::vector<double>& z = r.column("depth_true_m");
    const std::vector<double>& psi = r.column("yaw_true_rad");
    std::vector<double> u(t.size()), dz(t.size()), dpsi(t.size());
    const std::vector<double>& u_in = r.column(axis == Axis::heave ? "u_heave" : "u_yaw");
    for (std::size_t k = 0; k < t.size(); ++k) {
      u[k] = u_in[k] - u_in[0];
      dz[k] = z[k] - z[0];
      dpsi[k] = psi[k] - psi[0];
    }
    if (axis == Axis::heave) {
      f.heave = fit_percent(lti::lsim(paper_heave(), u, t).y, dz);
      f.coupled = fit_percent(lti::lsim(paper_coupled_tf(), u, t).y, dpsi);
    } else {
      f.yaw = fit_percent(lti::lsim(paper_yaw(), u, t).y, dpsi);
    }
  }
  return f;
}

TEST(Calibration, ReproducesThePaperModels) {
  for (std::uint64_t seed : {1u, 2u}) {
    const Fits f = calibration_fits(seed);
    RecordProperty("fit_eq30_heave_seed" + std::to_string(seed), std::to_string(f.heave));
    RecordProperty("fit_eq29_yaw_seed" + std::to_string(seed), std::to_string(f.yaw));
    RecordProperty("fit_eq17_coupled_seed" + std::to_string(seed), std::to_string(f.coupled));
    EXPECT_GE(f.heave, 90.0) << "eq 30, pattern " << seed;
    EXPECT_GE(f.yaw, 90.0) << "eq 29, pattern " << seed;
    EXPECT_GE(f.coupled, 90.0) << "eq 17, pattern " << seed;
  }
}

TEST(Linearize, MatchesTheSimulatorForSmallSignals) {
  VehicleParams p = default_params();
  p.depth_sensor.enabled = false;
  p.gyro.enabled = false;
  const LinearModels lin = linearize(p, 1.0);
  EXPECT_EQ(lin.yaw.order(), 3);  // yaw dynamics and the rear thrusters' lag
  EXPECT_TRUE(lti::is_stable(lin.heave));
  OpenLoopOptions o;
  o.excitation.amplitude = 2.0;
  o.excitation.duration_s = 100.0;
  Simulator sim(p, 1);
  const Record r = run_open_loop(sim, p, o);
  const auto& t = r.column("t");
  std::vector<double> u(t.size()), dz(t.size()), dpsi(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    u[k] = r.column("u_heave")[k] - r.column("u_heave")[0];
    dz[k] = r.column("depth_true_m")[k] - r.column("depth_true_m")[0];
    dpsi[k] = r.column("yaw_true_rad")[k] - r.column("yaw_true_rad")[0];
  }
  EXPECT_GT(fit_percent(dz, lti::lsim(lin.heave, u, t).y), 99.0);
  EXPECT_GT(fit_percent(dpsi, lti::lsim(lin.coupled, u, t).y), 99.0);
}

TEST(Linearize, HeaveAndYawHaveTheStructureOfEqs14To16) {
  // Without tether, buoyancy and thruster lag the model reduces to the paper's eq 14 and 15.
  VehicleParams p = default_params();
  p.tether_depth_stiffness_n_per_m = 0.0;
  p.tether_twist_stiffness_n_m_per_rad = 0.0;
  p.net_buoyancy_n = 0.1;
  p.vertical.time_constant_s = p.rear.time_constant_s = 1e-4;
  const LinearModels lin = linearize(p, 1.0);
  const double m = p.mass_kg + p.added_mass_kg, iz = p.yaw_inertia_kg_m2 + p.added_yaw_inertia_kg_m2;
  // z/F_t = 1/(m s^2 + b s) times the thrust gain: a pole at 0 and one at -b/m.
  bool integrator = false, drag_pole = false;
  for (const lti::Complex& pole : lti::poles(lin.heave)) {
    integrator = integrator || std::abs(pole) < 1e-6;
    drag_pole = drag_pole || std::abs(pole.real() + p.heave_linear_drag_n_s_per_m / m) < 1e-3;
  }
  EXPECT_TRUE(integrator);
  EXPECT_TRUE(drag_pole);
  bool yaw_drag = false;
  for (const lti::Complex& pole : lti::poles(lin.yaw)) yaw_drag = yaw_drag || std::abs(pole.real() + p.yaw_linear_drag_n_m_s_per_rad / iz) < 1e-3;
  EXPECT_TRUE(yaw_drag);
}

}  // namespace
}  // namespace microrov::vehicle
