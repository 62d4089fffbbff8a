// The native simulator speaking the vehicle's MAVLink: the firmware's own logic (fw::Vehicle,
// compiled for the host) fed from vehicle::Simulator's sensor models at the control rate, its
// thruster commands applied to the simulator. No emulator: the fast way to fly missions, with
// the same messages, parameters, modes and failsafes as the firmware.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "microrov/station/transport.hpp"
#include "microrov/station/vehicle_start.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/params.hpp"
#include "microrov/vehicle/turbidity.hpp"

namespace microrov::station {

struct SimTransportOptions {
  vehicle::VehicleParams params = vehicle::default_params();
  VehicleStart start;
  vehicle::TurbidityFieldParams water;  // sampled by the turbidity sensor at the true position
  vehicle::TurbiditySensorParams turbidity_sensor;
};

class SimTransport final : public Transport {
 public:
  explicit SimTransport(const SimTransportOptions& opt);
  ~SimTransport() override;

  void send(const std::uint8_t* data, std::size_t n) override;
  std::vector<std::uint8_t> advance(double dt_s) override;
  double now_s() const override;
  bool real_time() const override { return false; }
  std::string describe() const override;
  std::optional<vehicle::Truth> truth() const override;
  std::optional<double> true_turbidity_ntu() const override;
  // Holds the turbidity sensor's output at this voltage (a rail: a stuck or shorted sensor);
  // none gives it back to the water.
  void force_turbidity_volts(std::optional<double> v);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace microrov::station
