#include "microrov/fil/rig.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "microrov/vehicle/config.hpp"

namespace microrov::fil {

namespace {

// The lock-step holds the vehicle for one physics step while the firmware runs: a step longer
// than 1 ms would delay its thrust commands and sensor reads by up to that step (an ensemble's
// sample is written at the fast step for `simulate`, not for the emulator).
constexpr double max_lock_step_s = 0.001;

vehicle::VehicleParams lock_step_params(const vehicle::VehicleParams& p) {
  if (p.internal_step_s > max_lock_step_s * (1.0 + 1e-9)) {
    char step[32];
    std::snprintf(step, sizeof step, "%g", p.internal_step_s);
    throw std::invalid_argument(std::string("fil: the vehicle's simulation.internal_step_s is ") + step +
                                " s; the emulator runs in lock-step at most 0.001 s (set it to 0.001 or remove the key)");
  }
  return p;
}

}  // namespace

Rig::Rig(const RigOptions& opt)
    : opt_(opt),
      params_(lock_step_params(opt.params ? *opt.params : vehicle::default_params())),
      emu_(opt.elf, opt.eeprom),
      sim_(params_, opt.seed),
      outputs_(emu_, params_.vertical.max_command_units, params_.rear.max_command_units),
      uart_(emu_),
      cycles_(emu_),
      ms5837_(emu_),
      mpu_(emu_),
      adc0_(emu_, 0),
      water_(opt.water, opt.seed),
      turbidity_(opt.turbidity_sensor, opt.seed + 0x7475726262ull),
      cycles_per_step_(static_cast<std::uint64_t>(std::llround(params_.internal_step_s * cpu_hz))) {}

double Rig::pressure_mbar(double depth_m) const {
  return opt_.surface_pressure_mbar + opt_.water_density_kg_m3 * opt_.gravity_m_s2 * depth_m / 100.0;
}

// The sensors' latest samples into the emulated chips, and the turbidity sensor's output at
// the vehicle's true position into ADC0.
void Rig::serve_sensors() {
  const vehicle::Measurement m = sim_.measure();
  ms5837_.set_conditions(pressure_mbar(m.depth_m), opt_.water_temperature_c);
  mpu_.set_yaw_rate(m.yaw_rate_rad_s);
  const vehicle::State& x = sim_.state();
  turbidity_.sample(water_.ntu(x.north, x.east, x.z), params_.internal_step_s);
  adc0_.set_volts(forced_turbidity_v_ ? *forced_turbidity_v_ : turbidity_.volts());
}

void Rig::hold() {
  serve_sensors();
  commands_ = outputs_.commands();
  emu_.run_for(cycles_per_step_);
}

void Rig::step() {
  serve_sensors();
  // Commands as the firmware left them at the end of the previous step, held for this one.
  commands_ = outputs_.commands();
  sim_.set_commands(commands_);
  emu_.run_for(cycles_per_step_);
  sim_.advance(params_.internal_step_s);
}

void Rig::run_for(double seconds) {
  const auto n = static_cast<long long>(std::llround(seconds / params_.internal_step_s));
  for (long long i = 0; i < n; ++i) step();
}

}  // namespace microrov::fil
