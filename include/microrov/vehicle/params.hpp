// Parameters of the coupled heave-yaw vehicle model. The defaults are the calibrated MicroROV of
// data/vehicle/microrov.toml (every field's unit and source are documented there and in
// docs/vehicle-model.md); load_config() reads the same fields from a user's file.
#pragma once

namespace microrov::vehicle {

// Command in the paper's input units -> thrust in newtons, through a dead band, asymmetric
// forward/reverse gains, saturation of the command, and a first-order lag.
struct ThrusterParams {
  double gain_forward_n_per_unit = 0.0;
  double gain_reverse_n_per_unit = 0.0;
  double dead_band_units = 0.0;
  double max_command_units = 0.0;
  double time_constant_s = 0.0;
};

struct DepthSensorParams {
  bool enabled = true;
  double noise_std_m = 0.0;
  double quantization_m = 0.0;  // 0 = none
  double rate_hz = 50.0;
};

struct GyroParams {
  bool enabled = true;
  double noise_std_rad_s = 0.0;
  double bias_initial_rad_s = 0.0;
  double bias_walk_rad_s_per_sqrt_s = 0.0;  // random-walk drift of the bias
  double rate_hz = 50.0;
};

struct VehicleParams {
  // Rigid body (Table 1). Added mass and inertia are folded into the inertia, never applied as
  // forces from the previous step's acceleration.
  double mass_kg = 0.0;
  double added_mass_kg = 0.0;
  double yaw_inertia_kg_m2 = 0.0;
  double added_yaw_inertia_kg_m2 = 0.0;
  double thruster_arm_m = 0.0;  // centre of mass to each rear thruster

  // Heave (z positive down).
  double heave_linear_drag_n_s_per_m = 0.0;
  double heave_quadratic_drag_n_s2_per_m2 = 0.0;
  double net_buoyancy_n = 0.0;  // buoyancy minus weight, positive = floats

  // Yaw.
  double yaw_linear_drag_n_m_s_per_rad = 0.0;
  double yaw_quadratic_drag_n_m_s2_per_rad2 = 0.0;
  double heave_yaw_coupling_n_m_s_per_m = 0.0;  // drag torque per heave velocity (eqs 12-13)
  double thruster_reaction_m = 0.0;             // vertical thruster's reaction torque per newton
  double thruster_spin_up_reaction_m_s = 0.0;   // reaction of its rotor's acceleration, per N/s of thrust rate

  // Surge (body x forward): the rear pair's common-mode thrust against drag.
  double surge_added_mass_kg = 0.0;
  double surge_linear_drag_n_s_per_m = 0.0;
  double surge_quadratic_drag_n_s2_per_m2 = 0.0;

  // Tether.
  double tether_twist_stiffness_n_m_per_rad = 0.0;  // wound-up twist resists yaw (eq 17)
  double tether_depth_stiffness_n_per_m = 0.0;      // weight of tether paid out, per metre of depth
  double tether_depth_lag_s = 0.0;                  // the hanging tether settles with this lag
  double tether_quadratic_drag_n_s2_per_m3 = 0.0;   // heave drag per metre of tether paid out
  double tether_surge_drag_n_s2_per_m3 = 0.0;       // surge drag per metre paid out (depth + horizontal range)

  ThrusterParams vertical;
  ThrusterParams rear;  // each of the two rear thrusters

  DepthSensorParams depth_sensor;
  GyroParams gyro;

  double internal_step_s = 0.001;  // fixed RK4 step
  double control_rate_hz = 50.0;   // controller and telemetry rate
};

}  // namespace microrov::vehicle
