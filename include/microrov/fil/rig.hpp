// Firmware-in-the-loop: the emulated MCU and the nonlinear vehicle simulator advanced in
// lock-step. Each physics step (1 ms): the sensors' latest samples (vehicle::Simulator::measure)
// are put into the emulated MS5837 and MPU-6050, the thruster commands decoded from the PWM
// registers and direction pins are applied, the MCU runs 1 ms of cycles and the simulator is
// stepped 1 ms. The commands thus reach the vehicle at most one physics step late.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "microrov/fil/analog_input.hpp"
#include "microrov/fil/cycle_probe.hpp"
#include "microrov/fil/emulator.hpp"
#include "microrov/fil/mpu6050.hpp"
#include "microrov/fil/ms5837.hpp"
#include "microrov/fil/thruster_outputs.hpp"
#include "microrov/fil/uart_bridge.hpp"
#include "microrov/vehicle/params.hpp"
#include "microrov/vehicle/simulator.hpp"
#include "microrov/vehicle/turbidity.hpp"

namespace microrov::fil {

struct RigOptions {
  std::string elf;
  std::optional<vehicle::VehicleParams> params;  // default: the built-in vehicle
  std::uint64_t seed = 1;
  std::vector<std::uint8_t> eeprom;  // written before boot when not empty
  double surface_pressure_mbar = 1013.25;
  double water_density_kg_m3 = 997.0;
  double gravity_m_s2 = 9.80665;
  double water_temperature_c = 15.0;
  vehicle::TurbidityFieldParams water;  // the turbidity field (seeded by `seed`)
  vehicle::TurbiditySensorParams turbidity_sensor;
};

class Rig {
 public:
  explicit Rig(const RigOptions& opt);

  // Puts the vehicle at rest (vehicle::Simulator::settle) and the turbidity sensor settled in
  // the water there, without touching the MCU; returns the commands that hold it there.
  vehicle::Commands settle(double depth_m, std::optional<double> yaw_rad) {
    const vehicle::Commands trim = sim_.settle(depth_m, yaw_rad);
    const vehicle::State& x = sim_.state();
    turbidity_.settle(water_.ntu(x.north, x.east, x.z));
    return trim;
  }

  void step();                   // one physics step
  // One step of the MCU with the vehicle held still (sensors still served): for the boot and
  // the link set-up before an experiment starts.
  void hold();
  void run_for(double seconds);  // whole physics steps
  double physics_step_s() const { return params_.internal_step_s; }

  Emulator& emulator() { return emu_; }
  UartBridge& uart() { return uart_; }
  vehicle::Simulator& simulator() { return sim_; }
  const ThrusterOutputs& outputs() const { return outputs_; }
  const CycleProbe& cycles() const { return cycles_; }
  CycleProbe& cycles() { return cycles_; }
  Ms5837& depth_sensor() { return ms5837_; }
  Mpu6050& imu() { return mpu_; }
  const vehicle::Commands& commands() const { return commands_; }
  const vehicle::VehicleParams& params() const { return params_; }
  // The pressure the MS5837 reports for a measured depth.
  double pressure_mbar(double depth_m) const;
  // The turbidity field, and the sensor's output on ADC0 (forced to a voltage, e.g. a rail, to
  // test the firmware's checks; nullopt: the sensor model again).
  const vehicle::TurbidityField& water() const { return water_; }
  double turbidity_volts() const { return adc0_.volts(); }
  void force_turbidity_volts(std::optional<double> v) { forced_turbidity_v_ = v; }

 private:
  RigOptions opt_;
  vehicle::VehicleParams params_;
  Emulator emu_;
  vehicle::Simulator sim_;
  ThrusterOutputs outputs_;
  UartBridge uart_;
  CycleProbe cycles_;
  Ms5837 ms5837_;
  Mpu6050 mpu_;
  AnalogInput adc0_;
  vehicle::TurbidityField water_;
  vehicle::TurbiditySensor turbidity_;
  std::optional<double> forced_turbidity_v_;
  vehicle::Commands commands_;
  std::uint64_t cycles_per_step_;
  void serve_sensors();
};

}  // namespace microrov::fil
