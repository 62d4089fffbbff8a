// The vehicle's firmware in the emulator (fil::Rig) at the other end of the tether: the bytes go
// through the emulated UART, and each advance steps MCU and simulator in lock-step.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "microrov/fil/cycle_probe.hpp"
#include "microrov/fil/thruster_outputs.hpp"
#include "microrov/station/transport.hpp"
#include "microrov/station/vehicle_start.hpp"
#include "microrov/vehicle/params.hpp"

namespace microrov::station {

struct FilTransportOptions {
  std::string elf;  // empty: the firmware this build produced
  std::optional<vehicle::VehicleParams> params;  // default: the built-in vehicle
  VehicleStart start;
  std::vector<std::uint8_t> eeprom;  // written before boot when not empty
};

class FilTransport final : public Transport {
 public:
  // Throws std::runtime_error naming the ELF when it cannot be loaded.
  explicit FilTransport(const FilTransportOptions& opt);
  ~FilTransport() override;

  void send(const std::uint8_t* data, std::size_t n) override;
  std::vector<std::uint8_t> advance(double dt_s) override;
  double now_s() const override;
  bool real_time() const override { return false; }
  std::string describe() const override;
  std::optional<vehicle::Truth> truth() const override;
  std::optional<double> true_turbidity_ntu() const override;
  void force_turbidity_volts(std::optional<double> v);  // fil::Rig::force_turbidity_volts
  // Emulator health for the station's report.
  int resets() const;
  double emulated_s_per_wall_s() const;
  fil::CycleStats control_step_cycles() const;  // the firmware's control step (GPIOR0 probe)
  void clear_control_step_cycles();

  // The rig, for the FIL scenarios and the firmware's tests.
  // While held, advance runs the MCU with the vehicle held still (fil::Rig::hold): the boot and
  // the link set-up before an experiment.
  void hold(bool on);
  // Puts the vehicle at rest at this depth (and heading), its clock at 0 (fil::Rig::settle);
  // returns the commands that hold it there.
  vehicle::Commands settle(double depth_m, std::optional<double> yaw_rad);
  vehicle::Measurement measurement();           // the sensors' latest samples, as the chips serve them
  vehicle::Commands thruster_commands() const;  // decoded from the PWM and direction pins now
  fil::Pulse thruster_pulse(int index) const;  // fil::ThrusterOutputs::pulse: 0 vertical, 1 left, 2 right
  std::vector<std::uint8_t> eeprom() const;     // as the firmware left it

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace microrov::station
